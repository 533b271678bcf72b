// SPDX-License-Identifier: MIT
// mapping.overlay: the paper's registration by geometric centres.
#include "overlay.h"

#include <gtest/gtest.h>

#include "colorize.h"
#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::overlay;

namespace {

TriangleMesh translated(TriangleMesh m, const Vec3& d)
{
    for (auto& p : m.positions) {
        p += d;
    }
    return m;
}

Vec3 mean(const std::vector<Vec3>& p, const Vec3& offset = {})
{
    Vec3 s{};
    for (const Vec3& x : p) {
        s += x + offset;
    }
    return s / static_cast<double>(p.size());
}

}  // namespace

TEST(Overlay, CentreIsTheMeanOfTheVertices)
{
    // The cube's 8 corners are symmetric about the origin, so its centre is the translation.
    const TriangleMesh cube = translated(shapes::cube(2.0, 1), {1, -2, 3});
    const Vec3 c = vertex_centre(cube);
    EXPECT_NEAR(c.x, 1, 1e-15);
    EXPECT_NEAR(c.y, -2, 1e-15);
    EXPECT_NEAR(c.z, 3, 1e-15);
    EXPECT_THROW(vertex_centre(TriangleMesh{}), InvalidInputError);
}

TEST(Overlay, BothCentresLandOnTheOrigin)
{
    const TriangleMesh base = translated(shapes::icosphere(1.5, 2), {1, 2, 3});
    const TriangleMesh other = translated(shapes::torus(2.0, 0.5, 24, 12), {-4, 0.5, 5});
    const ScalarField f{.name = "d", .values = std::vector<double>(base.n_vertices(), 0.0)};
    OverlaySettings s;
    s.other_color = {0.1f, 0.2f, 0.3f, 0.4f};
    const MappingOutput out = overlay_meshes({.mesh = base, .field = f, .other = &other}, s);
    const Vec3 cb = mean(base.positions, out.mesh_offset);
    const Vec3 co = mean(out.geometry.positions);
    EXPECT_NEAR(norm(cb), 0, 1e-12);
    EXPECT_NEAR(norm(co), 0, 1e-12);
    EXPECT_NEAR(norm(out.mesh_offset + Vec3{1, 2, 3}), 0, 1e-12);
    // The other mesh is only translated: same faces, same shape.
    EXPECT_EQ(out.geometry.faces, other.faces);
    EXPECT_NEAR(norm((out.geometry.positions[5] - out.geometry.positions[0]) -
                     (other.positions[5] - other.positions[0])),
                0, 1e-12);
    ASSERT_EQ(out.colors.size(), base.n_vertices());
    EXPECT_EQ(out.colors[0], s.base_color);
    ASSERT_EQ(out.geometry.colors.size(), other.n_vertices());
    EXPECT_EQ(out.geometry.colors[7], s.other_color);
    ASSERT_EQ(out.legend.size(), 2u);
    EXPECT_EQ(out.legend[0].label.rfind("BASE", 0), 0u);
    EXPECT_EQ(out.legend[1].label.rfind("OTHER", 0), 0u);
    EXPECT_EQ(out.legend[1].color, s.other_color);
}

TEST(Overlay, MissingOtherMeshIsInvalidInput)
{
    const TriangleMesh base = shapes::icosphere(1.0, 1);
    const ScalarField f{.name = "d", .values = std::vector<double>(base.n_vertices(), 0.0)};
    const std::string msg = test::error_message<InvalidInputError>(
        [&] { overlay_meshes({.mesh = base, .field = f}, OverlaySettings{}); });
    EXPECT_NE(msg.find("MappingInput::other"), std::string::npos) << msg;
}

TEST(Overlay, HexColoursParseAndBadOnesAreParamErrors)
{
    const Rgba c = mapping::parse_hex_color("base_color", "#ff8000");
    EXPECT_EQ(c, (Rgba{1.0f, 128 / 255.0f, 0.0f, 1.0f}));
    EXPECT_EQ(mapping::parse_hex_color("k", "FF800080"),
              (Rgba{1.0f, 128 / 255.0f, 0.0f, 128 / 255.0f}));
    for (const char* bad : {"", "#", "#ff80", "#gg0000", "#ff800", "red", "#ff8000ff00"}) {
        const std::string msg =
            test::error_message<ParamError>([&] { mapping::parse_hex_color("other_color", bad); });
        EXPECT_EQ(msg.rfind("other_color: '" + std::string(bad) + "'", 0), 0u) << msg;
    }
}

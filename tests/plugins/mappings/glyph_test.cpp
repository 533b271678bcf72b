// SPDX-License-Identifier: MIT
// mapping.glyph: filter counts, lengths, directions and closed outward boxes.
#include "glyph.h"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::glyph;

namespace {

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

// Values 0, 0.5, 1, ..., with ties, on the vertices of a 6 x 6 grid (49 vertices).
std::vector<double> grid_values(std::size_t n)
{
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        v[i] = 0.5 * static_cast<double>((i * 7) % 13);
    }
    return v;
}

double signed_volume(const TriangleMesh& m, std::size_t first_face, std::size_t faces)
{
    double vol = 0;
    for (std::size_t f = first_face; f < first_face + faces; ++f) {
        const auto& t = m.faces[f];
        vol += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6;
    }
    return vol;
}

}  // namespace

TEST(Glyph, CountsFollowHighAndLowPassExactly)
{
    const TriangleMesh mesh = shapes::plane_grid(6, 6);
    const ScalarField f = field(grid_values(mesh.n_vertices()));
    for (double hp : {0.0, 0.5, 2.0, 3.25, 6.0, 7.0}) {
        for (double lp : {0.0, 1.0, 3.0, 4.5, 6.0, 3.4e10}) {
            GlyphSettings s;
            s.high_pass = hp;
            s.low_pass = lp;
            std::size_t expected = 0;
            for (double v : f.values) {
                expected += v != 0 && v >= hp && v <= lp;  // brute force of the paper's filters
            }
            const MappingOutput out = box_glyphs({.mesh = mesh, .field = f}, s);
            EXPECT_EQ(out.glyph_count, expected) << hp << " " << lp;
            EXPECT_EQ(out.geometry.faces.size(), 12 * expected);
            EXPECT_EQ(out.geometry.positions.size(), 8 * expected);
            EXPECT_EQ(out.geometry.colors.size(), 8 * expected);
        }
    }
}

TEST(Glyph, LengthsAreProportionalToValuesAlongNormals)
{
    const TriangleMesh mesh = shapes::icosphere(2.0, 2);
    std::vector<double> v(mesh.n_vertices());
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = 1 + static_cast<double>(i % 5);  // 1..5
    }
    const ScalarField f = field(v);
    GlyphSettings s;
    s.scale = 0.1;
    s.width = 0.01;
    const MappingOutput out = box_glyphs({.mesh = mesh, .field = f}, s);
    ASSERT_EQ(out.glyph_count, mesh.n_vertices());
    const double diag = bounding_box(mesh).diagonal();
    const std::vector<Vec3> n = vertex_normals(mesh);
    double longest = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3* c = &out.geometry.positions[8 * i];
        const Vec3 bottom = (c[0] + c[1] + c[2] + c[3]) / 4;
        const Vec3 top = (c[4] + c[5] + c[6] + c[7]) / 4;
        EXPECT_NEAR(norm(bottom - mesh.positions[i]), 0, 1e-12);
        const double length = norm(top - bottom);
        EXPECT_NEAR(length, 0.1 * diag * v[i] / 5, 1e-12);
        EXPECT_NEAR(norm(normalized(top - bottom) - n[i]), 0, 1e-12);
        EXPECT_NEAR(norm(c[1] - c[0]), 0.01 * diag, 1e-12);
        EXPECT_NEAR(norm(c[2] - c[0]), 0.01 * diag, 1e-12);
        longest = std::max(longest, length);
        // The colour of the glyph is the colormap colour of its value.
        EXPECT_EQ(out.geometry.colors[8 * i],
                  mapping::sample(mapping::ColormapId::Rainbow, (v[i] - 1) / 4));
    }
    EXPECT_NEAR(longest, 0.1 * diag, 1e-12);
}

TEST(Glyph, BoxesAreClosedAndOutward)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 1);
    const ScalarField f = field(grid_values(mesh.n_vertices()), FieldKind::Signed);
    std::vector<double> signed_values = f.values;
    for (std::size_t i = 0; i < signed_values.size(); i += 2) {
        signed_values[i] = -signed_values[i];  // inward glyphs too
    }
    const ScalarField sf = field(signed_values, FieldKind::Signed);
    GlyphSettings s;
    s.width = 0.02;
    const MappingOutput out = box_glyphs({.mesh = mesh, .field = sf}, s);
    ASSERT_GT(out.glyph_count, 0u);
    const TriangleMesh& g = out.geometry;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& t : g.faces) {
        for (int k = 0; k < 3; ++k) {
            ++edges[{t[k], t[(k + 1) % 3]}];
        }
    }
    for (const auto& [e, count] : edges) {
        EXPECT_EQ(count, 1);
        EXPECT_EQ(edges.count({e.second, e.first}), 1u);  // every edge twice, opposite ways
    }
    const double diag = bounding_box(mesh).diagonal();
    for (std::size_t b = 0; b < out.glyph_count; ++b) {
        const Vec3* c = &g.positions[8 * b];
        const double length = norm((c[4] + c[7]) / 2 - (c[0] + c[3]) / 2);
        // Divergence theorem: a closed outward box has volume width^2 * length > 0.
        EXPECT_NEAR(signed_volume(g, 12 * b, 12), std::pow(0.02 * diag, 2) * length, 1e-12);
    }
    // A negative value points inward: the glyph's top is closer to the centre than its base.
    std::size_t box = 0;
    for (std::size_t i = 0; i < signed_values.size(); ++i) {
        if (signed_values[i] == 0) {
            continue;
        }
        const Vec3* c = &g.positions[8 * box++];
        const bool inward = norm((c[4] + c[7]) / 2) < norm((c[0] + c[3]) / 2);
        EXPECT_EQ(inward, signed_values[i] < 0) << i;
    }
}

TEST(Glyph, SpecialValuesColourTheMeshAndGetNoGlyph)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({1, 5e10, std::numeric_limits<double>::quiet_NaN(), 2});
    const MappingOutput out = box_glyphs({.mesh = mesh, .field = f}, GlyphSettings{});
    EXPECT_EQ(out.glyph_count, 2u);
    ASSERT_EQ(out.colors.size(), 4u);
    EXPECT_EQ(out.colors[0], base_mesh_color);
    EXPECT_EQ(out.colors[1], mapping::overflow_color);
    EXPECT_EQ(out.colors[2], mapping::nonfinite_color);
    EXPECT_EQ(out.legend.size(), 2u);
    EXPECT_EQ(out.range.lo, 1);
    EXPECT_EQ(out.range.hi, 2);
}

TEST(Glyph, GivenNormalsAreUsedAndMustFitTheMesh)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({1, 1, 1, 1});
    const std::vector<Vec3> n(4, Vec3{0, 3, 0});  // not unit: normalised
    const MappingOutput out =
        box_glyphs({.mesh = mesh, .field = f, .vertex_normals = &n}, GlyphSettings{});
    ASSERT_EQ(out.glyph_count, 4u);
    const Vec3* c = out.geometry.positions.data();
    EXPECT_NEAR(norm(normalized((c[4] - c[0])) - Vec3{0, 1, 0}), 0, 1e-12);
    const std::vector<Vec3> wrong(3, Vec3{0, 0, 1});
    EXPECT_THROW(box_glyphs({.mesh = mesh, .field = f, .vertex_normals = &wrong}, GlyphSettings{}),
                 InvalidInputError);
    const ScalarField short_field = field({1, 2});
    EXPECT_THROW(box_glyphs({.mesh = mesh, .field = short_field}, GlyphSettings{}),
                 InvalidInputError);
}

// SPDX-License-Identifier: MIT
// mapping.perturbation: exact bump heights along the normals, signs, undisplaced special values,
// an invisible input mesh and the legend's scale.
#include "perturbation.h"

#include <cmath>
#include <limits>
#include <utility>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;
using namespace meshdiff::perturbation;

namespace {

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

// The exact normals of a sphere about the origin: p / |p|.
std::vector<Vec3> radial(const TriangleMesh& m)
{
    std::vector<Vec3> n;
    for (const Vec3& p : m.positions) {
        n.push_back(normalized(p));
    }
    return n;
}

PerturbationSettings fixed_range(double lo, double hi)
{
    PerturbationSettings s;
    s.colors.range = {.mode = mapping::RangeSpec::Mode::Fixed, .lo = lo, .hi = hi};
    return s;
}

}  // namespace

TEST(Perturbation, ConstantFieldMovesEveryVertexByValueTimesScaleTimesDiagonal)
{
    const double r = 2.0;
    const TriangleMesh mesh = shapes::icosphere(r, 3);
    const double diag = bounding_box(mesh).diagonal();
    const std::vector<Vec3> n = radial(mesh);
    for (double c : {0.25, 0.5, 1.0}) {
        // A fixed range [0, 1]: one unit of the field is scale·diag of bump.
        PerturbationSettings s = fixed_range(0, 1);
        s.scale = 0.1;
        const ScalarField f = field(std::vector<double>(mesh.n_vertices(), c));
        const MappingOutput out = displace({.mesh = mesh, .field = f, .vertex_normals = &n}, s);
        ASSERT_EQ(out.geometry.positions.size(), mesh.n_vertices());
        const double bump = c * 0.1 * diag;
        for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
            // On the analytic sphere: every vertex now lies on the sphere of radius r + bump.
            EXPECT_NEAR(norm(out.geometry.positions[i]), r + bump, 1e-12) << i;
            EXPECT_NEAR(norm(out.geometry.positions[i] - mesh.positions[i]), bump, 1e-12);
        }
    }
    // range=data: the largest |value| is the whole scale, whatever the value is.
    PerturbationSettings s;
    const ScalarField f = field(std::vector<double>(mesh.n_vertices(), 7.5));
    const MappingOutput out = displace({.mesh = mesh, .field = f, .vertex_normals = &n}, s);
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
        EXPECT_NEAR(norm(out.geometry.positions[i]), r + 0.05 * diag, 1e-12) << i;
    }
}

TEST(Perturbation, MovesAlongTheComputedVertexNormalsProportionally)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 2);
    std::vector<double> v(mesh.n_vertices());
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = 1 + static_cast<double>(i % 5);  // 1..5, range=data: 5 is the tallest
    }
    PerturbationSettings s;
    s.scale = 0.2;
    const MappingOutput out = displace({.mesh = mesh, .field = field(v)}, s);
    const std::vector<Vec3> n = vertex_normals(mesh);
    const double diag = bounding_box(mesh).diagonal();
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 d = out.geometry.positions[i] - mesh.positions[i];
        EXPECT_NEAR(norm(d - (0.2 * diag * v[i] / 5) * n[i]), 0, 1e-12) << i;
    }
}

TEST(Perturbation, SignedMovesInwardForNegativeValuesUnsignedUsesMagnitude)
{
    const double r = 1.5;
    const TriangleMesh mesh = shapes::icosphere(r, 2);
    const std::vector<Vec3> n = radial(mesh);
    const double diag = bounding_box(mesh).diagonal();
    std::vector<double> v(mesh.n_vertices());
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = (i % 2 ? -1.0 : 1.0) * 0.5;
    }
    const ScalarField f = field(v, FieldKind::Signed);
    for (bool signed_values : {true, false}) {
        PerturbationSettings s = fixed_range(-1, 1);
        s.signed_values = signed_values;
        const MappingOutput out = displace({.mesh = mesh, .field = f, .vertex_normals = &n}, s);
        for (std::size_t i = 0; i < v.size(); ++i) {
            const double sign = signed_values && v[i] < 0 ? -1 : 1;
            EXPECT_NEAR(norm(out.geometry.positions[i]), r + sign * 0.5 * 0.05 * diag, 1e-12)
                << i << " signed " << signed_values;
        }
    }
    EXPECT_EQ(bump_height(-2, 4, 10, fixed_range(-1, 1)), -0.05 * 10 * 0.5);
    PerturbationSettings u;
    u.signed_values = false;
    EXPECT_EQ(bump_height(-2, 4, 10, u), 0.05 * 10 * 0.5);
    EXPECT_EQ(bump_height(9, 4, 10, u), 0.05 * 10);  // beyond the range: clamps
    EXPECT_EQ(bump_height(3, 0, 10, u), 0.05 * 10);  // a range of zeros: any other is beyond
    EXPECT_EQ(bump_height(0, 0, 10, u), 0.0);
}

TEST(Perturbation, SpecialValuesStayInPlaceAndAreCounted)
{
    const TriangleMesh mesh = shapes::icosphere(1.0, 1);
    std::vector<double> v(mesh.n_vertices(), 1.0);
    v[0] = std::numeric_limits<double>::quiet_NaN();
    v[1] = std::numeric_limits<double>::infinity();
    v[2] = 5e10;  // beyond the paper's MAX
    const MappingOutput out = displace({.mesh = mesh, .field = field(v)}, PerturbationSettings{});
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(out.geometry.positions[i], mesh.positions[i]) << i;
    }
    EXPECT_GT(norm(out.geometry.positions[3] - mesh.positions[3]), 0);
    EXPECT_EQ(out.geometry.colors[0], mapping::nonfinite_color);
    EXPECT_EQ(out.geometry.colors[1], mapping::nonfinite_color);
    EXPECT_EQ(out.geometry.colors[2], mapping::overflow_color);
    EXPECT_EQ(out.geometry.colors[3], plain_color);
    ASSERT_EQ(out.legend.size(), 3u);
    EXPECT_NE(out.legend[1].label.find("overflow"), std::string::npos);
    EXPECT_NE(out.legend[1].label.find("1 vertex, not displaced"), std::string::npos);
    EXPECT_NE(out.legend[2].label.find("undefined"), std::string::npos);
    EXPECT_NE(out.legend[2].label.find("2 vertices, not displaced"), std::string::npos);
    EXPECT_EQ(out.range.lo, 1);
    EXPECT_EQ(out.range.hi, 1);
}

TEST(Perturbation, InputMeshIsFullyTransparentAndTheCopyKeepsItsFaces)
{
    const TriangleMesh mesh = shapes::torus(1.0, 0.3, 24, 12);
    std::vector<double> v(mesh.n_vertices());
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = std::sin(0.3 * static_cast<double>(i));
    }
    for (auto map : {std::optional<mapping::ColormapId>{},
                     std::optional<mapping::ColormapId>{mapping::ColormapId::Viridis}}) {
        PerturbationSettings s;
        s.colormap = map;
        const MappingOutput out = displace({.mesh = mesh, .field = field(v)}, s);
        ASSERT_EQ(out.colors.size(), mesh.n_vertices());
        for (const Rgba& c : out.colors) {
            EXPECT_EQ(c.a, 0.0f);
        }
        EXPECT_EQ(out.geometry.n_faces(), mesh.n_faces());
        EXPECT_EQ(out.geometry.faces, mesh.faces);
        ASSERT_EQ(out.geometry.colors.size(), mesh.n_vertices());
        EXPECT_EQ(out.ramp.size(), 256u);
        for (std::size_t i = 0; i < v.size(); ++i) {
            EXPECT_EQ(out.geometry.colors[i].a, 1.0f);
            if (map) {
                const double t = (v[i] - out.range.lo) / (out.range.hi - out.range.lo);
                const Rgba c = mapping::sample(*map, t);
                EXPECT_NEAR(out.geometry.colors[i].g, c.g, 1e-6) << i;
            } else {
                EXPECT_EQ(out.geometry.colors[i], plain_color);
            }
        }
    }
}

TEST(Perturbation, LegendGivesTheBumpHeightOfOneUnit)
{
    const TriangleMesh mesh = shapes::cube(2.0, 2);  // diagonal 2·sqrt(3)
    const ScalarField f = {.name = "distance",
                           .values = std::vector<double>(mesh.n_vertices(), 0.5)};
    PerturbationSettings s;
    s.scale = 0.1;
    const MappingOutput out = displace({.mesh = mesh, .field = f}, s);
    ASSERT_FALSE(out.legend.empty());
    // 0.5 is the largest |value|: its bump is 0.1·2·sqrt(3) = 0.346, so 1 unit is 0.693.
    EXPECT_NE(out.legend[0].label.find("bump height: 1 unit of distance = 0.693 mesh units"),
              std::string::npos)
        << out.legend[0].label;
    const ScalarField zero = {.name = "distance",
                              .values = std::vector<double>(mesh.n_vertices(), 0.0)};
    const MappingOutput flat = displace({.mesh = mesh, .field = zero}, s);
    EXPECT_EQ(flat.geometry.positions, mesh.positions);
    EXPECT_NE(flat.legend[0].label.find("none"), std::string::npos);
}

TEST(Perturbation, GivenNormalsMustFitTheMesh)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({1, 1, 1, 1});
    const std::vector<Vec3> wrong(3, Vec3{0, 0, 1});
    EXPECT_THROW(displace({.mesh = mesh, .field = f, .vertex_normals = &wrong}, {}),
                 InvalidInputError);
    const ScalarField short_field = field({1, 2});
    EXPECT_THROW(displace({.mesh = mesh, .field = short_field}, {}), InvalidInputError);
}

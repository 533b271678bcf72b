// SPDX-License-Identifier: MIT
#include "edge_curvature.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "mesh_checks.h"
#include "metric_checks.h"
#include "curvature_test_meshes.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::curvature;
using std::numbers::pi;

using test::field_of;
using test::scalar_of;

namespace {

double max_deviation_from_flat(int subdivisions, double eta)
{
    const auto e = edge_curvature(shapes::icosphere(1.0, subdivisions), eta);
    double worst = 0;
    for (double x : e) {
        worst = std::max(worst, std::abs(x - 1 / (pi + eta)));
    }
    return worst;
}

// Two triangles on the edge (0, 1) whose normals are `bend` radians apart.
TriangleMesh hinge(double bend)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(bend), std::sin(bend)}};
    m.faces = {{0, 1, 2}, {1, 0, 3}};
    return m;
}

}  // namespace

TEST(EdgeCurvature, FlatInteriorVertexIsOneOverPiPlusEta)
{
    const int n = 5;
    const TriangleMesh m = shapes::plane_grid(n, n, 2.0);
    for (double eta : {0.5, 0.1, 1.0}) {
        CurvatureFlags flags;
        const auto e = edge_curvature(m, eta, &flags);
        // The two corners of the grid that hold a single triangle have no two-face edge.
        EXPECT_EQ(flags.no_two_face_edge, 2u);
        EXPECT_EQ(flags.boundary, static_cast<std::size_t>(4 * n));
        for (std::size_t v = 0; v < e.size(); ++v) {
            if (has(flags.bits[v], VertexFlag::NoTwoFaceEdge)) {
                EXPECT_TRUE(std::isnan(e[v])) << "vertex " << v;
                EXPECT_TRUE(has(flags.bits[v], VertexFlag::Boundary)) << "vertex " << v;
            } else {
                EXPECT_NEAR(e[v], 1 / (pi + eta), 1e-15) << "vertex " << v;
            }
        }
    }
}

TEST(EdgeCurvature, HingeFollowsEquationFive)
{
    const double eta = 0.5;
    for (double bend : {0.0, 0.3, pi / 2, 2.5, pi - 1e-9}) {
        CurvatureFlags flags;
        const auto e = edge_curvature(hinge(bend), eta, &flags);
        // Vertices 0 and 1 see one two-face edge; 2 and 3 only boundary edges.
        EXPECT_NEAR(e[0], 1 / (pi - bend + eta), 1e-9) << "bend " << bend;
        EXPECT_NEAR(e[1], 1 / (pi - bend + eta), 1e-9) << "bend " << bend;
        EXPECT_TRUE(std::isnan(e[2]));
        EXPECT_TRUE(std::isnan(e[3]));
        EXPECT_EQ(flags.no_two_face_edge, 2u);
        EXPECT_EQ(flags.boundary, 4u);
    }
    // Folded back onto itself the value is 1/η: finite, as η is there for.
    EXPECT_NEAR(edge_curvature(hinge(pi), eta)[0], 1 / eta, 1e-6);
}

TEST(EdgeCurvature, CubeEdgesMixRightAnglesAndFlatEdges)
{
    const double eta = 0.5;
    const TriangleMesh m = shapes::cube(2.0, 4);
    const auto e = edge_curvature(m, eta);
    // Independent count: every distinct edge, and whether it runs along an edge of the cube.
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Face& f : m.faces) {
        for (int k = 0; k < 3; ++k) {
            edges.insert(std::minmax(f[k], f[(k + 1) % 3]));
        }
    }
    std::vector<double> sum(m.n_vertices(), 0);
    std::vector<int> count(m.n_vertices(), 0);
    for (const auto& [a, b] : edges) {
        // An edge runs along an edge of the cube, where its faces meet at a right angle, when
        // its midpoint has two coordinates on the cube's faces (exact: the grid is dyadic).
        const Vec3 mid = (m.positions[a] + m.positions[b]) / 2;
        const bool along =
            (std::abs(mid.x) == 1) + (std::abs(mid.y) == 1) + (std::abs(mid.z) == 1) >= 2;
        const double w = along ? 1 / (pi / 2 + eta) : 1 / (pi + eta);
        for (std::uint32_t v : {a, b}) {
            sum[v] += w;
            ++count[v];
        }
    }
    int creased = 0;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        EXPECT_NEAR(e[v], sum[v] / count[v], 1e-12) << "vertex " << v;
        creased += e[v] > 1 / (pi + eta) + 1e-9;
    }
    // Every vertex on a cube edge (12 edges × 3 inner points + 8 corners) sees a crease.
    EXPECT_EQ(creased, 12 * 3 + 8);
}

TEST(EdgeCurvature, IcosphereTendsToFlatAsItIsRefined)
{
    double previous = max_deviation_from_flat(2, 0.5);
    for (int s = 3; s <= 6; ++s) {
        const double d = max_deviation_from_flat(s, 0.5);
        std::cout << "[measured] icosphere(1, " << s << ") max |E_c - 1/(pi + eta)| " << d << "\n";
        // The dihedral bend halves with the edge length.
        EXPECT_LT(d, 0.6 * previous);
        previous = d;
    }
}

TEST(EdgeCurvature, NonManifoldEdgeIsNotAmongTheTwoFaceEdges)
{
    // Three triangles on the edge (0, 1), plus a fourth that gives vertex 2 a two-face edge.
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}, {1.5, 1, 0}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 2}};
    CurvatureFlags flags;
    const auto e = edge_curvature(m, 0.5, &flags);
    EXPECT_EQ(flags.non_manifold, 2u);
    // Edge (1, 2) is the only two-face edge: flat, so 1 and 2 get 1/(π + η).
    EXPECT_NEAR(e[1], 1 / (pi + 0.5), 1e-15);
    EXPECT_NEAR(e[2], 1 / (pi + 0.5), 1e-15);
    for (std::uint32_t v : {0u, 3u, 4u, 5u}) {
        EXPECT_TRUE(std::isnan(e[v])) << "vertex " << v;
        EXPECT_TRUE(has(flags.bits[v], VertexFlag::NoTwoFaceEdge)) << "vertex " << v;
    }
    EXPECT_EQ(flags.no_two_face_edge, 4u);
}

TEST(EdgeCurvature, ZeroAreaTriangleAndUnreferencedVertexAreFlaggedNeverInfinite)
{
    TriangleMesh m = shapes::icosphere(1.0, 2);
    const auto first = static_cast<std::uint32_t>(m.n_vertices());
    m.positions.push_back({2, 0, 0});
    m.positions.push_back({3, 0, 0});
    m.positions.push_back({4, 0, 0});
    m.faces.push_back({first, first + 1, first + 2});  // collinear: zero area
    m.positions.push_back({9, 9, 9});                  // unreferenced
    CurvatureFlags flags;
    const auto e = edge_curvature(m, 0.5, &flags);
    EXPECT_EQ(flags.degenerate, 3u);
    EXPECT_EQ(flags.unreferenced, 1u);
    EXPECT_EQ(flags.no_two_face_edge, 0u);
    EXPECT_EQ(flags.undefined(), 4u);
    for (std::size_t v = 0; v < e.size(); ++v) {
        EXPECT_FALSE(std::isinf(e[v])) << "vertex " << v;
        EXPECT_EQ(std::isnan(e[v]), v >= first) << "vertex " << v;
        EXPECT_EQ(std::isnan(e[v]), (flags.bits[v] & undefined_bits) != 0) << "vertex " << v;
    }
}

TEST(EdgeCurvature, EdgesOfAZeroAreaCapAreLeftOut)
{
    // clang-format off
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, -1, 0}, {1, 0, 0}};
    m.faces = {{0, 4, 2}, {4, 1, 2}, {0, 1, 4},
               {1, 0, 3}};
    // clang-format on
    CurvatureFlags flags;
    const auto e = edge_curvature(m, 0.5, &flags);
    // The midpoint keeps edge (4, 2) between the two halves; its edges to 0 and 1 touch the cap.
    EXPECT_NEAR(e[4], 1 / (pi + 0.5), 1e-15);
    // Every other edge of 0, 1 and 3 is a boundary edge or touches the cap: no usable edge.
    for (std::uint32_t v : {0u, 1u, 3u}) {
        EXPECT_TRUE(std::isnan(e[v])) << "vertex " << v;
    }
    EXPECT_NEAR(e[2], 1 / (pi + 0.5), 1e-15);
    EXPECT_EQ(flags.no_two_face_edge, 3u);
}

TEST(EdgeCurvature, EtaMustBePositive)
{
    const TriangleMesh m = shapes::icosphere(1.0, 1);
    EXPECT_THROW(edge_curvature(m, 0.0), InvalidInputError);
    EXPECT_THROW(edge_curvature(m, -1.0), InvalidInputError);
    EXPECT_THROW(edge_curvature(m, std::nan("")), InvalidInputError);
}

TEST(EdgeCurvature, RigidMotionChangesNothing)
{
    const TriangleMesh m = shapes::torus(1.0, 0.35, 40, 20);
    const auto a = edge_curvature(m, 0.5);
    const auto b = edge_curvature(test::rigidly_moved(m), 0.5);
    for (std::size_t v = 0; v < a.size(); ++v) {
        EXPECT_NEAR(a[v], b[v], 1e-9 * a[v]) << "vertex " << v;
    }
}

TEST(EdgeCurvaturePlugin, IcosphereAgainstItselfHasZeroDifference)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.edge_curvature.so");
    ASSERT_TRUE(reg.load_errors().empty()) << reg.load_errors().front().reason;
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "edge_curvature");
    const auto eta = std::find_if(info.params.begin(), info.params.end(),
                                  [](const ParamSpec& s) { return s.key == "eta"; });
    ASSERT_NE(eta, info.params.end());
    EXPECT_EQ(std::get<double>(eta->default_value), 0.5);
    for (const char* key : {"normal_check", "transfer", "influence_radius", "difference"}) {
        EXPECT_TRUE(std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& s) {
            return s.key == key;
        })) << key;
    }
    const TriangleMesh m = shapes::icosphere(1.0, 3);
    const Comparison cmp(m, m);
    const MetricResult r = reg.metric(info).compute(
        cmp, Registry::params_for(info, {{"edge_curvature.eta", "0.25"}}), Progress::none());
    const MetricField* base = field_of(r, "base");
    const MetricField* diff = field_of(r, "difference");
    ASSERT_TRUE(base && diff && field_of(r, "other") && field_of(r, "flags") == nullptr);
    EXPECT_EQ(base->field.name, "edge_curvature_base");
    EXPECT_EQ(diff->field.name, "edge_curvature_difference");
    EXPECT_EQ(base->field.unit, "");
    const auto direct = edge_curvature(m, 0.25);
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        EXPECT_EQ(base->field.values[v], direct[v]);
        EXPECT_EQ(diff->field.values[v], 0.0) << "vertex " << v;
    }
    const MetricField* flags = field_of(r, "");
    ASSERT_TRUE(flags);
    EXPECT_EQ(flags->field.name, "edge_curvature_flags");
    EXPECT_EQ(scalar_of(r, "flagged.no_two_face_edge"), 0.0);
    EXPECT_EQ(scalar_of(r, "flagged_other.no_two_face_edge"), 0.0);
    EXPECT_EQ(scalar_of(r, "flagged.boundary"), 0.0);
}

TEST(EdgeCurvaturePlugin, EmptyMeshIsInvalidInput)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.edge_curvature.so");
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "edge_curvature");
    const TriangleMesh good = shapes::icosphere(1.0, 1);
    TriangleMesh empty;
    empty.positions = {{0, 0, 0}};
    const Comparison cmp(good, empty);
    EXPECT_THROW(reg.metric(info).compute(cmp, Registry::params_for(info, {}), Progress::none()),
                 InvalidInputError);
}

TEST(EdgeCurvature, SharedNeighbourhoodGivesTheUncachedValuesAtAnyThreadCount)
{
    const TriangleMesh base = test::defect_sphere();
    const TriangleMesh other = shapes::icosphere(1, 3);
    const Comparison cmp(base, other, 0, 4);
    const auto nb = shared_neighbourhood(cmp, base);
    CurvatureFlags flags;
    const auto uncached = edge_curvature(base, 0.3, &flags);
    for (int threads : {1, 2, 4}) {
        CurvatureFlags cached_flags;
        EXPECT_TRUE(test::same_bits(
            edge_curvature(*nb, 0.3, cmp.base_face_normals(), cached_flags, threads), uncached))
            << threads;
        EXPECT_EQ(cached_flags.bits, flags.bits);
        EXPECT_EQ(cached_flags.no_two_face_edge, flags.no_two_face_edge);
        // The normals computed on the way are meshdiff::face_normals to the last bit.
        CurvatureFlags own_flags;
        EXPECT_TRUE(test::same_bits(edge_curvature(*nb, 0.3, own_flags, threads), uncached))
            << threads;
        EXPECT_EQ(own_flags.bits, flags.bits);
    }
}

// SPDX-License-Identifier: MIT
#include "gaussian_curvature.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/geometry.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "mesh_checks.h"
#include "metric_checks.h"
#include "test_support.h"
#include "curvature_test_meshes.h"

using namespace meshdiff;
using namespace meshdiff::curvature;
using std::numbers::pi;

namespace {

;

// Per-vertex error of K on a torus against cos v / (r (R + r cos v)).
test::ErrorSummary torus_error(double major, double minor, int n_major, int n_minor)
{
    const TriangleMesh m = shapes::torus(major, minor, n_major, n_minor);
    return test::error_against(m, gaussian_curvature(m), [&](const Vec3& p) {
        return shapes::torus_gaussian_curvature(major, minor, shapes::torus_tube_angle(major, p));
    });
}

// Σ Δθ over the vertices with a value: K·A/3 summed.
double total_deficit(const TriangleMesh& m)
{
    const auto k = gaussian_curvature(m);
    const auto third = vertex_areas(m);
    double sum = 0;
    for (std::size_t v = 0; v < k.size(); ++v) {
        sum += k[v] * third[v];
    }
    return sum;
}

// Number of faces at every vertex.
std::vector<int> valences(const TriangleMesh& m)
{
    std::vector<int> n(m.n_vertices(), 0);
    for (const Face& f : m.faces) {
        for (std::uint32_t v : f) {
            ++n[v];
        }
    }
    return n;
}

bool is_flagged(const CurvatureFlags& f, std::size_t v, VertexFlag flag)
{
    return has(f.bits[v], flag);
}

}  // namespace

TEST(GaussianCurvature, IcosphereGivesInverseRadiusSquared)
{
    std::vector<double> at_unit;
    for (double r : {1.0, 2.5}) {
        const TriangleMesh m = shapes::icosphere(r, 6);
        const auto degree = valences(m);
        CurvatureFlags flags;
        const auto k = gaussian_curvature(m, &flags);
        const double truth = 1 / (r * r);
        double mean = 0, worst_regular = 0, worst_irregular = 0;
        int irregular = 0;
        for (std::size_t v = 0; v < k.size(); ++v) {
            mean += k[v];
            const double e = std::abs(k[v] - truth) / truth;
            if (degree[v] == 6) {
                worst_regular = std::max(worst_regular, e);
            } else {
                ++irregular;
                worst_irregular = std::max(worst_irregular, e);
            }
        }
        mean /= static_cast<double>(k.size());
        std::cout << "[measured] icosphere(" << r << ", 6) K: mean error "
                  << 100 * std::abs(mean - truth) / truth << " %, worst valence-6 vertex "
                  << 100 * worst_regular << " %, worst of the 12 valence-5 vertices "
                  << 100 * worst_irregular << " %\n";
        EXPECT_NEAR(mean, truth, 0.005 * truth);
        EXPECT_LT(worst_regular, 0.01);
        // note: eq. 3 divides by the barycentric area A/3, which at the 12 valence-5 vertices of
        // the icosahedron is not their share of the sphere; their error (14.6 %) does not fall
        // with refinement. It is a property of the formula, bounded here so it cannot grow.
        EXPECT_EQ(irregular, 12);
        EXPECT_LT(worst_irregular, 0.16);
        EXPECT_EQ(flags.boundary + flags.non_manifold + flags.degenerate + flags.unreferenced, 0u);
        if (at_unit.empty()) {
            at_unit = k;
        } else {
            // The same mesh scaled by s: K scales by 1/s² at every vertex.
            for (std::size_t v = 0; v < k.size(); ++v) {
                EXPECT_NEAR(k[v] * r * r, at_unit[v], 1e-9 * at_unit[v]);
            }
        }
    }
}

TEST(GaussianCurvature, TorusMatchesAnalyticAndErrorFallsQuadratically)
{
    const double major = 1.0, minor = 0.4;
    const test::ErrorSummary coarse = torus_error(major, minor, 64, 32);
    const test::ErrorSummary fine = torus_error(major, minor, 128, 64);
    std::cout << "[measured] torus K error (64,32): rms " << coarse.rms << " max " << coarse.max
              << "; (128,64): rms " << fine.rms << " max " << fine.max << "; ratio rms "
              << coarse.rms / fine.rms << " max " << coarse.max / fine.max << "\n";
    // |K| reaches 1/(r (R − r)) = 4.2 on the inner equator.
    EXPECT_LT(coarse.max, 0.05);
    EXPECT_GT(coarse.rms / fine.rms, 3.0);
    EXPECT_GT(coarse.max / fine.max, 3.0);
}

TEST(GaussianCurvature, CubeCornersHaveDeficitHalfPiAndTheRestIsFlat)
{
    const TriangleMesh m = shapes::cube(2.0, 4);
    const auto k = gaussian_curvature(m);
    const auto third = vertex_areas(m);
    int corners = 0;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const Vec3& p = m.positions[v];
        const bool corner = std::abs(p.x) == 1 && std::abs(p.y) == 1 && std::abs(p.z) == 1;
        const double deficit = k[v] * third[v];
        if (corner) {
            ++corners;
            EXPECT_NEAR(deficit, pi / 2, 1e-12) << "corner " << v;
        } else {
            EXPECT_NEAR(deficit, 0, 1e-12) << "vertex " << v;
        }
    }
    EXPECT_EQ(corners, 8);
    EXPECT_NEAR(total_deficit(m), 4 * pi, 1e-10);
}

TEST(GaussianCurvature, GaussBonnetHoldsOnClosedMeshes)
{
    EXPECT_NEAR(total_deficit(shapes::icosphere(1.7, 4)), 4 * pi, 1e-9);
    EXPECT_NEAR(total_deficit(shapes::uv_sphere(0.3, 17, 9)), 4 * pi, 1e-9);
    EXPECT_NEAR(total_deficit(shapes::torus(2.0, 0.5, 40, 20)), 0, 1e-9);
    const TriangleMesh torus = shapes::torus(2.0, 0.5, 40, 20);
    const MeshNeighbourhood nb(torus);
    double sum = 0;
    for (double d : angle_deficit(nb)) {
        sum += d;
    }
    EXPECT_NEAR(sum, 0, 1e-9);
}

TEST(GaussianCurvature, PlaneGridIsFlatInsideAndFlagsItsBoundary)
{
    const int n = 6;
    const TriangleMesh m = shapes::plane_grid(n, n, 3.0);
    CurvatureFlags flags;
    const auto k = gaussian_curvature(m, &flags);
    EXPECT_EQ(flags.boundary, static_cast<std::size_t>(4 * n));
    EXPECT_EQ(flags.non_manifold + flags.degenerate + flags.unreferenced, 0u);
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const Vec3& p = m.positions[v];
        const bool edge = p.x == 0 || p.y == 0 || p.x == 3.0 || p.y == 3.0;
        EXPECT_EQ(is_flagged(flags, v, VertexFlag::Boundary), edge) << "vertex " << v;
        ASSERT_TRUE(std::isfinite(k[v])) << "vertex " << v;
        const bool corner = (p.x == 0 || p.x == 3.0) && (p.y == 0 || p.y == 3.0);
        if (!edge) {
            EXPECT_NEAR(k[v], 0, 1e-12) << "vertex " << v;
        } else if (!corner) {
            // Boundary formula: π − π along a straight border.
            EXPECT_NEAR(k[v], 0, 1e-12) << "vertex " << v;
        } else {
            // A square corner turns by π/2: the boundary deficit π − π/2.
            EXPECT_GT(k[v], 0) << "vertex " << v;
        }
    }
}

TEST(GaussianCurvature, ZeroAreaTriangleAndUnreferencedVertexAreFlaggedNeverInfinite)
{
    TriangleMesh m = shapes::plane_grid(4, 4, 1.0);
    const auto grid_vertices = static_cast<std::uint32_t>(m.n_vertices());
    // Three collinear vertices in a triangle of their own: zero area, every vertex degenerate.
    m.positions.push_back({2, 0, 0});
    m.positions.push_back({3, 0, 0});
    m.positions.push_back({4, 0, 0});
    m.faces.push_back({grid_vertices, grid_vertices + 1, grid_vertices + 2});
    // A face with a repeated corner on a vertex of its own: degenerate too.
    m.positions.push_back({5, 5, 5});
    m.faces.push_back({grid_vertices + 3, grid_vertices + 3, 0});
    // Used by no face.
    m.positions.push_back({9, 9, 9});
    CurvatureFlags flags;
    const auto k = gaussian_curvature(m, &flags);
    EXPECT_EQ(flags.degenerate, 4u);
    EXPECT_EQ(flags.unreferenced, 1u);
    EXPECT_EQ(flags.undefined(), 5u);
    std::size_t nan = 0;
    for (std::size_t v = 0; v < k.size(); ++v) {
        EXPECT_FALSE(std::isinf(k[v])) << "vertex " << v;
        const bool undefined = (flags.bits[v] & undefined_bits) != 0;
        EXPECT_EQ(std::isnan(k[v]), undefined) << "vertex " << v;
        nan += std::isnan(k[v]);
    }
    EXPECT_EQ(nan, 5u);
    EXPECT_TRUE(is_flagged(flags, grid_vertices + 4, VertexFlag::Unreferenced));
    EXPECT_EQ(flags.bits[grid_vertices + 4], bit(VertexFlag::Unreferenced));
    EXPECT_TRUE(is_flagged(flags, grid_vertices + 1, VertexFlag::Degenerate));
}

TEST(GaussianCurvature, ZeroAreaCapInsideAFlatGridKeepsItFlat)
{
    // Triangle (a, b, d) split at the midpoint c of ab into (a, c, d), (c, b, d) and the cap
    // (a, b, c) of zero area, which keeps edge ab two-faced.
    // clang-format off
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, -1, 0}, {1, 0, 0}};
    m.faces = {{0, 4, 2}, {4, 1, 2}, {0, 1, 4},   // upper half, cap
               {1, 0, 3}};                        // lower neighbour across ab
    // clang-format on
    CurvatureFlags flags;
    const auto k = gaussian_curvature(m, &flags);
    EXPECT_EQ(flags.degenerate, 0u);
    EXPECT_EQ(flags.non_manifold, 0u);
    EXPECT_FALSE(is_flagged(flags, 4, VertexFlag::Boundary));
    // The midpoint is interior: π + π/2 + π/2 from the halves and π from the cap.
    EXPECT_NEAR(k[4], 0, 1e-12);
}

TEST(GaussianCurvature, PinchedVertexIsNonManifoldAndKeepsAValue)
{
    // Two tetrahedra sharing vertex 0 only.
    // clang-format off
    TriangleMesh m;
    m.positions = {{0, 0, 0},
                   {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                   {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
               {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
    // clang-format on
    CurvatureFlags flags;
    const auto k = gaussian_curvature(m, &flags);
    EXPECT_EQ(flags.non_manifold, 1u);
    EXPECT_TRUE(is_flagged(flags, 0, VertexFlag::NonManifold));
    EXPECT_TRUE(std::isfinite(k[0]));
    // Over all six faces: 2π − 6 · π/2.
    const auto third = vertex_areas(m);
    EXPECT_NEAR(k[0] * third[0], 2 * pi - 3 * pi, 1e-12);
}

TEST(GaussianCurvature, NonManifoldEdgeFlagsBothEnds)
{
    // Three triangles on the edge (0, 1).
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    CurvatureFlags flags;
    const auto k = gaussian_curvature(m, &flags);
    EXPECT_EQ(flags.non_manifold, 2u);
    EXPECT_TRUE(is_flagged(flags, 0, VertexFlag::NonManifold));
    EXPECT_TRUE(is_flagged(flags, 1, VertexFlag::NonManifold));
    EXPECT_EQ(flags.boundary, 5u);
    for (double x : k) {
        EXPECT_TRUE(std::isfinite(x));
    }
}

TEST(GaussianCurvature, RigidMotionChangesNothing)
{
    const TriangleMesh m = shapes::torus(1.0, 0.35, 40, 20);
    const auto a = gaussian_curvature(m);
    const auto b = gaussian_curvature(test::rigidly_moved(m));
    const double scale = 1 / (0.35 * (1.0 - 0.35));
    for (std::size_t v = 0; v < a.size(); ++v) {
        EXPECT_NEAR(a[v], b[v], 1e-9 * scale) << "vertex " << v;
    }
}

TEST(GaussianCurvaturePlugin, IcosphereAgainstItselfHasZeroDifference)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.gaussian_curvature.so");
    ASSERT_TRUE(reg.load_errors().empty()) << reg.load_errors().front().reason;
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "gaussian_curvature");
    for (const char* key : {"normal_check", "transfer", "influence_radius", "difference"}) {
        EXPECT_TRUE(std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& s) {
            return s.key == key;
        })) << key;
    }
    const TriangleMesh m = shapes::icosphere(1.0, 3);
    const Comparison cmp(m, m);
    const MetricResult r =
        reg.metric(info).compute(cmp, Registry::params_for(info, {}), Progress::none());

    auto field = [&](const std::string& key) -> const MetricField* {
        for (const auto& f : r.fields) {
            if (f.report_key == key) {
                return &f;
            }
        }
        return nullptr;
    };
    const MetricField* base = field("base");
    const MetricField* other = field("other");
    const MetricField* diff = field("difference");
    const MetricField* flags = field("");
    ASSERT_TRUE(base && other && diff && flags);
    EXPECT_EQ(base->field.name, "gaussian_curvature_base");
    EXPECT_EQ(other->field.name, "gaussian_curvature_other");
    EXPECT_EQ(diff->field.name, "gaussian_curvature_difference");
    EXPECT_EQ(flags->field.name, "gaussian_curvature_flags");
    EXPECT_EQ(base->field.unit, "1/length^2");
    EXPECT_EQ(base->field.kind, FieldKind::Signed);
    ASSERT_EQ(diff->field.values.size(), m.n_vertices());
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        EXPECT_EQ(diff->field.values[v], 0.0) << "vertex " << v;
        EXPECT_EQ(other->field.values[v], base->field.values[v]) << "vertex " << v;
        EXPECT_EQ(flags->field.values[v], 0.0);
    }
    auto scalar = [&](const std::string& key) {
        for (const auto& [k, x] : r.scalars) {
            if (k == key) {
                return x;
            }
        }
        ADD_FAILURE() << "no scalar " << key;
        return -1.0;
    };
    for (const char* reason : {"boundary", "non_manifold", "degenerate", "unreferenced"}) {
        EXPECT_EQ(scalar(std::string("flagged.") + reason), 0.0);
        EXPECT_EQ(scalar(std::string("flagged_other.") + reason), 0.0);
    }
    EXPECT_TRUE(r.warnings.empty());
}

TEST(GaussianCurvaturePlugin, CountsFlaggedVerticesOfBothMeshes)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.gaussian_curvature.so");
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "gaussian_curvature");
    const TriangleMesh base = shapes::plane_grid(3, 3, 1.0);
    TriangleMesh other = base;
    other.positions.push_back({0.5, 0.5, 0.0});  // unreferenced
    const Comparison cmp(base, other);
    const MetricResult r =
        reg.metric(info).compute(cmp, Registry::params_for(info, {}), Progress::none());
    double boundary = -1, unreferenced_other = -1;
    for (const auto& [k, x] : r.scalars) {
        boundary = k == "flagged.boundary" ? x : boundary;
        unreferenced_other = k == "flagged_other.unreferenced" ? x : unreferenced_other;
    }
    EXPECT_EQ(boundary, 12.0);
    EXPECT_EQ(unreferenced_other, 1.0);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("OTHER"), std::string::npos);
}

TEST(GaussianCurvature, SharedNeighbourhoodIsBuiltOnceAndGivesTheUncachedValues)
{
    const TriangleMesh base = test::defect_sphere();
    const TriangleMesh other = shapes::icosphere(1, 3);
    const Comparison cmp(base, other, 0, 4);
    const auto nb = shared_neighbourhood(cmp, base);
    EXPECT_EQ(shared_neighbourhood(cmp, base), nb);
    // The reversed comparison has the same meshes: the same neighbourhoods.
    EXPECT_EQ(shared_neighbourhood(cmp.reversed(), base), nb);
    EXPECT_EQ(shared_neighbourhood(cmp.reversed(), other), shared_neighbourhood(cmp, other));
    EXPECT_NE(shared_neighbourhood(cmp, other), nb);

    CurvatureFlags flags;
    const auto uncached = gaussian_curvature(base, &flags);
    EXPECT_GT(flags.non_manifold, 0u);
    EXPECT_GT(flags.unreferenced, 0u);
    EXPECT_EQ(nb->vertex_flags(), flags.bits);
    // Parallel over the vertices and serial: the same sums to the last bit.
    for (int threads : {1, 2, 4}) {
        EXPECT_TRUE(test::same_bits(gaussian_curvature(*nb, threads), uncached)) << threads;
        EXPECT_TRUE(
            test::same_bits(angle_deficit(*nb, threads), angle_deficit(MeshNeighbourhood(base))))
            << threads;
        EXPECT_EQ(MeshNeighbourhood(base, threads).incident_area(), nb->incident_area());
    }
}

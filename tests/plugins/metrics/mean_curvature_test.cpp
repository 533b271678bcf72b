// SPDX-License-Identifier: MIT
#include "mean_curvature.h"

#include <algorithm>
#include <cmath>
#include <iostream>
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

using test::field_of;
using test::scalar_of;

namespace {

;

// Per-vertex error of H on a torus against (R + 2 r cos v) / (2 r (R + r cos v)).
test::ErrorSummary torus_error(double major, double minor, int n_major, int n_minor)
{
    const TriangleMesh m = shapes::torus(major, minor, n_major, n_minor);
    return test::error_against(m, mean_curvature(m), [&](const Vec3& p) {
        return shapes::torus_mean_curvature(major, minor, shapes::torus_tube_angle(major, p));
    });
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

}  // namespace

TEST(MeanCurvature, IcosphereGivesInverseRadius)
{
    std::vector<double> at_unit;
    for (double r : {1.0, 0.25}) {
        const TriangleMesh m = shapes::icosphere(r, 6);
        const auto degree = valences(m);
        const auto h = mean_curvature(m);
        const double truth = 1 / r;
        double mean = 0, worst_regular = 0, worst_irregular = 0;
        int irregular = 0;
        for (std::size_t v = 0; v < h.size(); ++v) {
            ASSERT_GT(h[v], 0) << "outward normals give a positive H, vertex " << v;
            mean += h[v];
            const double e = std::abs(h[v] - truth) / truth;
            if (degree[v] == 6) {
                worst_regular = std::max(worst_regular, e);
            } else {
                ++irregular;
                worst_irregular = std::max(worst_irregular, e);
            }
        }
        mean /= static_cast<double>(h.size());
        std::cout << "[measured] icosphere(" << r << ", 6) H: mean error "
                  << 100 * std::abs(mean - truth) / truth << " %, worst valence-6 vertex "
                  << 100 * worst_regular << " %, worst of the 12 valence-5 vertices "
                  << 100 * worst_irregular << " %\n";
        EXPECT_NEAR(mean, truth, 0.005 * truth);
        EXPECT_LT(worst_regular, 0.01);
        // note: the barycentric area A/3 is not the share of the sphere of the 12 valence-5
        // vertices; their error (14.6 %) does not fall with refinement (a property of the
        // normalisation DESIGN §3 prescribes), bounded here so it cannot grow.
        EXPECT_EQ(irregular, 12);
        EXPECT_LT(worst_irregular, 0.16);
        if (at_unit.empty()) {
            at_unit = h;
        } else {
            // The same mesh scaled by s: H scales by 1/s at every vertex.
            for (std::size_t v = 0; v < h.size(); ++v) {
                EXPECT_NEAR(h[v] * r, at_unit[v], 1e-9 * at_unit[v]);
            }
        }
    }
}

TEST(MeanCurvature, TorusMatchesAnalyticAndErrorFallsQuadratically)
{
    const double major = 1.0, minor = 0.4;
    const test::ErrorSummary coarse = torus_error(major, minor, 64, 32);
    const test::ErrorSummary fine = torus_error(major, minor, 128, 64);
    std::cout << "[measured] torus H error (64,32): rms " << coarse.rms << " max " << coarse.max
              << "; (128,64): rms " << fine.rms << " max " << fine.max << "; ratio rms "
              << coarse.rms / fine.rms << " max " << coarse.max / fine.max << "\n";
    EXPECT_LT(coarse.max, 0.01);
    EXPECT_GT(coarse.rms / fine.rms, 3.0);
    EXPECT_GT(coarse.max / fine.max, 3.0);
}

TEST(MeanCurvature, TorusWithNegativeInnerCurvatureKeepsTheSign)
{
    // r > R/2: the inner equator is a saddle with H = (R − 2r) / (2r (R − r)) < 0.
    const double major = 1.0, minor = 0.6;
    const TriangleMesh m = shapes::torus(major, minor, 128, 64);
    const auto h = mean_curvature(m);
    int negative = 0;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const double truth = shapes::torus_mean_curvature(
            major, minor, shapes::torus_tube_angle(major, m.positions[v]));
        EXPECT_NEAR(h[v], truth, 0.01) << "vertex " << v;
        negative += h[v] < 0;
    }
    EXPECT_GT(negative, 0);
}

TEST(MeanCurvature, PaperNormalizationIsAThirdOfStandard)
{
    const TriangleMesh m = shapes::torus(1.0, 0.3, 48, 24);
    const auto standard = mean_curvature(m, Normalization::Standard);
    const auto paper = mean_curvature(m, Normalization::Paper);
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        EXPECT_DOUBLE_EQ(3 * paper[v], standard[v]) << "vertex " << v;
    }
    EXPECT_EQ(normalization_from("paper"), Normalization::Paper);
    EXPECT_EQ(normalization_from("standard"), Normalization::Standard);
    EXPECT_THROW(normalization_from("voronoi"), ParamError);
}

TEST(MeanCurvature, InwardNormalsFlipTheSign)
{
    const TriangleMesh out = shapes::icosphere(1.0, 3);
    TriangleMesh in = out;
    for (Face& f : in.faces) {
        std::swap(f[1], f[2]);
    }
    const auto a = mean_curvature(out);
    const auto b = mean_curvature(in);
    for (std::size_t v = 0; v < a.size(); ++v) {
        EXPECT_GT(a[v], 0);
        EXPECT_NEAR(b[v], -a[v], 1e-12) << "vertex " << v;
    }
}

TEST(MeanCurvature, PlaneGridIsFlatInsideAndFlagsItsBoundary)
{
    const int n = 6;
    const TriangleMesh m = shapes::plane_grid(n, n, 3.0);
    CurvatureFlags flags;
    const auto h = mean_curvature(m, Normalization::Standard, &flags);
    EXPECT_EQ(flags.boundary, static_cast<std::size_t>(4 * n));
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const Vec3& p = m.positions[v];
        const bool edge = p.x == 0 || p.y == 0 || p.x == 3.0 || p.y == 3.0;
        EXPECT_EQ(has(flags.bits[v], VertexFlag::Boundary), edge) << "vertex " << v;
        EXPECT_TRUE(std::isfinite(h[v])) << "vertex " << v;
        if (!edge) {
            EXPECT_NEAR(h[v], 0, 1e-12) << "vertex " << v;
        }
    }
}

TEST(MeanCurvature, ZeroAreaCapMakesTheVerticesItTouchesUndefined)
{
    // Triangle (a, b, d) split at the midpoint c of ab into (a, c, d), (c, b, d) and the cap
    // (a, b, c) of zero area. The cap has no finite cotangents and their limit depends on how it
    // degenerated: a, b and c are undefined (NaN, flagged), d and the far corner keep a value.
    // clang-format off
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, -1, 0}, {1, 0, 0}};
    m.faces = {{0, 4, 2}, {4, 1, 2}, {0, 1, 4},
               {1, 0, 3}};
    // clang-format on
    CurvatureFlags flags;
    const auto h = mean_curvature(m, Normalization::Standard, &flags);
    EXPECT_EQ(flags.degenerate, 0u);
    EXPECT_EQ(flags.degenerate_neighbour, 3u);
    EXPECT_EQ(flags.undefined(), 3u);
    for (std::uint32_t v : {0u, 1u, 4u}) {
        EXPECT_TRUE(has(flags.bits[v], VertexFlag::DegenerateNeighbour)) << v;
        EXPECT_TRUE(std::isnan(h[v])) << v;
    }
    for (std::uint32_t v : {2u, 3u}) {
        EXPECT_TRUE(std::isfinite(h[v])) << v;
    }
}

TEST(MeanCurvature, TJunctionSliverOnACreaseIsUndefinedNotZero)
{
    // A crease (two planes at 90 degrees along the x axis) with a T-junction: the vertex at the
    // crease's midpoint is joined by a zero-area sliver to the crease's ends. The limit term of
    // the sliver made |H| = 0 there, a value no surface through that crease has.
    // clang-format off
    TriangleMesh m;
    m.positions = {{-1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.faces = {{0, 2, 3}, {2, 1, 3}, {1, 0, 4}, {0, 1, 2}};
    // clang-format on
    CurvatureFlags flags;
    const auto h = mean_curvature(m, Normalization::Standard, &flags);
    EXPECT_TRUE(has(flags.bits[2], VertexFlag::DegenerateNeighbour));
    EXPECT_TRUE(std::isnan(h[2]));
    EXPECT_TRUE(std::isfinite(h[3]));
    EXPECT_TRUE(std::isfinite(h[4]));
}

TEST(MeanCurvature, ZeroAreaTriangleAndUnreferencedVertexAreFlaggedNeverInfinite)
{
    TriangleMesh m = shapes::icosphere(1.0, 2);
    const auto first = static_cast<std::uint32_t>(m.n_vertices());
    m.positions.push_back({2, 0, 0});
    m.positions.push_back({3, 0, 0});
    m.positions.push_back({4, 0, 0});
    m.faces.push_back({first, first + 1, first + 2});  // collinear: zero area
    m.positions.push_back({9, 9, 9});                  // unreferenced
    CurvatureFlags flags;
    const auto h = mean_curvature(m, Normalization::Standard, &flags);
    EXPECT_EQ(flags.degenerate, 3u);
    EXPECT_EQ(flags.unreferenced, 1u);
    for (std::size_t v = 0; v < h.size(); ++v) {
        EXPECT_FALSE(std::isinf(h[v])) << "vertex " << v;
        EXPECT_EQ(std::isnan(h[v]), v >= first) << "vertex " << v;
    }
}

TEST(MeanCurvature, WrongNormalCountThrows)
{
    const TriangleMesh m = shapes::icosphere(1.0, 1);
    const std::vector<Vec3> normals(3);
    EXPECT_THROW(mean_curvature(m, Normalization::Standard, nullptr, &normals), InvalidInputError);
}

TEST(MeanCurvature, RigidMotionChangesNothing)
{
    const TriangleMesh m = shapes::torus(1.0, 0.35, 40, 20);
    const auto a = mean_curvature(m);
    const auto b = mean_curvature(test::rigidly_moved(m));
    const double scale = 1 / 0.35;
    for (std::size_t v = 0; v < a.size(); ++v) {
        EXPECT_NEAR(a[v], b[v], 1e-9 * scale) << "vertex " << v;
    }
}

TEST(MeanCurvaturePlugin, IcosphereAgainstItselfHasZeroDifference)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.mean_curvature.so");
    ASSERT_TRUE(reg.load_errors().empty()) << reg.load_errors().front().reason;
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "mean_curvature");
    for (const char* key :
         {"normalization", "normal_check", "transfer", "influence_radius", "difference"}) {
        EXPECT_TRUE(std::any_of(info.params.begin(), info.params.end(), [&](const ParamSpec& s) {
            return s.key == key;
        })) << key;
    }
    const TriangleMesh m = shapes::icosphere(1.0, 3);
    const Comparison cmp(m, m);
    const MetricResult r =
        reg.metric(info).compute(cmp, Registry::params_for(info, {}), Progress::none());
    const std::vector<std::pair<std::string, std::string>> expected = {
        {"base", "mean_curvature_base"},
        {"other", "mean_curvature_other"},
        {"difference", "mean_curvature_difference"},
        {"magnitude_base", "mean_curvature_magnitude_base"},
        {"magnitude_other", "mean_curvature_magnitude_other"},
        {"magnitude_difference", "mean_curvature_magnitude_difference"},
        {"", "mean_curvature_flags"},
    };
    for (const auto& [key, name] : expected) {
        const MetricField* f = field_of(r, key);
        ASSERT_TRUE(f) << key;
        EXPECT_EQ(f->field.name, name);
        ASSERT_EQ(f->field.values.size(), m.n_vertices());
    }
    EXPECT_EQ(field_of(r, "base")->field.unit, "1/length");
    EXPECT_EQ(field_of(r, "base")->field.kind, FieldKind::Signed);
    EXPECT_EQ(field_of(r, "magnitude_base")->field.kind, FieldKind::Magnitude);
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        EXPECT_EQ(field_of(r, "difference")->field.values[v], 0.0) << "vertex " << v;
        EXPECT_EQ(field_of(r, "magnitude_difference")->field.values[v], 0.0) << "vertex " << v;
        EXPECT_EQ(field_of(r, "magnitude_base")->field.values[v],
                  std::abs(field_of(r, "base")->field.values[v]));
    }
}

TEST(MeanCurvaturePlugin, SignedDifferenceAndPaperNormalization)
{
    Registry reg;
    reg.load_library(test::plugin_dir() / "metric.mean_curvature.so");
    const ComponentInfo& info = reg.find(ComponentKind::Metric, "mean_curvature");
    // A flipped copy: H' = −H, so the signed difference is 2H and the absolute fields agree.
    const TriangleMesh base = shapes::icosphere(2.0, 3);
    TriangleMesh other = base;
    for (Face& f : other.faces) {
        std::swap(f[1], f[2]);
    }
    const Comparison cmp(base, other);
    ParamSet params = Registry::params_for(
        info, {{"mean_curvature.difference", "signed"}, {"mean_curvature.normalization", "paper"}});
    const MetricResult r = reg.metric(info).compute(cmp, params, Progress::none());
    const auto standard = mean_curvature(base);
    for (std::size_t v = 0; v < base.n_vertices(); ++v) {
        const double h = field_of(r, "base")->field.values[v];
        EXPECT_DOUBLE_EQ(3 * h, standard[v]);
        EXPECT_NEAR(field_of(r, "difference")->field.values[v], 2 * h, 1e-12);
        EXPECT_NEAR(field_of(r, "magnitude_difference")->field.values[v], 0, 1e-12);
    }
    EXPECT_EQ(field_of(r, "difference")->field.kind, FieldKind::Signed);
}

TEST(MeanCurvature, SharedNeighbourhoodGivesTheUncachedValuesAtAnyThreadCount)
{
    const TriangleMesh base = test::defect_sphere();
    const TriangleMesh other = shapes::icosphere(1, 3);
    const Comparison cmp(base, other, 0, 4);
    const auto nb = shared_neighbourhood(cmp, base);
    for (const auto normalization : {Normalization::Standard, Normalization::Paper}) {
        CurvatureFlags flags;
        const auto uncached = mean_curvature(base, normalization, &flags);
        EXPECT_EQ(mean_curvature_flags(*nb), flags.bits);
        EXPECT_GT(flags.degenerate + flags.unreferenced, 0u);
        for (int threads : {1, 2, 4}) {
            EXPECT_TRUE(test::same_bits(
                mean_curvature(*nb, normalization, cmp.base_vertex_normals(), threads), uncached))
                << threads;
        }
    }
}

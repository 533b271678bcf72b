// SPDX-License-Identifier: MIT
#include "hausdorff.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh.h"
#include "meshdiff/shapes.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"
#include "morton_bvh.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

// Rounding slack of a distance that two different code paths compute.
constexpr double eps = 1e-12;

// An independent estimate of h(S, S'): every face of S sampled on a barycentric grid of
// `n` steps per edge, each sample's distance brute-forced against every face of S'.
// It is a lower bound of h that converges to h as n grows.
double brute_force_hausdorff(const TriangleMesh& s, const TriangleMesh& other, int n,
                             std::vector<double>* per_face = nullptr)
{
    double h = 0;
    if (per_face) {
        per_face->assign(s.n_faces(), 0.0);
    }
    for (std::size_t f = 0; f < s.n_faces(); ++f) {
        const Vec3& a = s.positions[s.faces[f][0]];
        const Vec3& b = s.positions[s.faces[f][1]];
        const Vec3& c = s.positions[s.faces[f][2]];
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                const Vec3 p = a * (1 - u - v) + b * u + c * v;
                double d = HUGE_VAL;
                for (const Face& t : other.faces) {
                    d = std::min(
                        d, closest_point_on_triangle(p, other.positions[t[0]],
                                                     other.positions[t[1]], other.positions[t[2]])
                               .distance);
                }
                h = std::max(h, d);
                if (per_face) {
                    (*per_face)[f] = std::max((*per_face)[f], d);
                }
            }
        }
    }
    return h;
}

// Largest distance of a vertex of S: what a vertex-only Hausdorff distance would report.
double vertex_hausdorff(const TriangleMesh& s, const TriangleMesh& other)
{
    const TriangleBvh index(other);
    double h = 0;
    for (const Vec3& p : s.positions) {
        h = std::max(h, index.closest(p).distance);
    }
    return h;
}

TriangleMesh translated(TriangleMesh m, const Vec3& t)
{
    for (Vec3& p : m.positions) {
        p += t;
    }
    return m;
}

// Checks one direction against the brute-force estimate `brute` (a lower bound of h):
// brute <= h <= upper and h - tol <= upper - tol <= lower.
void expect_bounds(const hausdorff::OneSided& h, double brute, double tol)
{
    EXPECT_TRUE(h.converged);
    EXPECT_LE(h.lower, h.upper);
    EXPECT_LE(h.upper - h.lower, tol + eps);
    EXPECT_LE(brute, h.upper + eps);
    EXPECT_GE(h.lower, brute - tol - eps);
}

}  // namespace

TEST(Hausdorff, MeshAgainstItselfIsZero)
{
    const TriangleMesh m = test::radial_noise(shapes::icosphere(1.0, 2), 0.05, 1);
    const Comparison cmp(m, m);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    EXPECT_LE(r.base_to_other.lower, eps);
    EXPECT_LE(r.base_to_other.upper, r.tolerance);
    EXPECT_LE(r.other_to_base.lower, eps);
    EXPECT_LE(r.other_to_base.upper, r.tolerance);
    EXPECT_LE(r.symmetric_upper, r.tolerance);
}

TEST(Hausdorff, TranslatedPlaneGivesExactOffset)
{
    const double d = 0.1;
    const TriangleMesh flat = shapes::plane_grid(8, 8);
    const TriangleMesh up = translated(flat, {0, 0, d});
    const Comparison cmp(flat, up);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    for (const hausdorff::OneSided* h : {&r.base_to_other, &r.other_to_base}) {
        EXPECT_NEAR(h->lower, d, eps);
        EXPECT_GE(h->upper, d - eps);
        EXPECT_LE(h->upper, d + r.tolerance);
    }
    EXPECT_NEAR(r.symmetric_lower, d, eps);
}

TEST(Hausdorff, RaisedVertexGivesItsHeightAndLessBackwards)
{
    // plane_grid(6, 6) with interior vertex (2, 3) raised by delta: a tent of height delta.
    const int n = 6;
    const double delta = 0.1, a = 1.0 / n;
    const TriangleMesh flat = shapes::plane_grid(n, n);
    TriangleMesh tent = flat;
    tent.positions[3 * (n + 1) + 2].z = delta;
    const double tol_rel = 1e-4;

    // Tent onto flat: the apex is the farthest point, at exactly delta.
    const Comparison down(tent, flat);
    const hausdorff::Result r = hausdorff::compute(down, tol_rel);
    EXPECT_NEAR(r.base_to_other.lower, delta, eps);
    EXPECT_LE(r.base_to_other.upper, delta + r.tolerance);
    // Flat onto tent: nearer than delta everywhere. Below the apex the nearest tent facet is
    // one whose slope runs along the grid diagonal, at delta a / sqrt(a^2 + 2 delta^2).
    const hausdorff::OneSided& back = r.other_to_base;
    const double below_apex = delta * a / std::sqrt(a * a + 2 * delta * delta);
    EXPECT_LT(back.upper, delta);
    EXPECT_GE(back.upper, below_apex - eps);
    expect_bounds(back, brute_force_hausdorff(flat, tent, 24), r.tolerance);
}

TEST(Hausdorff, MaximumInsideAFaceIsFound)
{
    // Two big triangles over a fine surface with a smooth bump away from every vertex: the
    // vertex-only distance misses the bump, the surface distance must not.
    const TriangleMesh coarse = shapes::plane_grid(1, 1);
    TriangleMesh bumpy = translated(shapes::plane_grid(48, 48, 1.2), {-0.1, -0.1, 0});
    for (Vec3& p : bumpy.positions) {
        const double r2 = (p.x - 0.3) * (p.x - 0.3) + (p.y - 0.62) * (p.y - 0.62);
        p.z = 0.08 * std::exp(-r2 / 0.02);
    }
    const Comparison cmp(coarse, bumpy);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    const double brute = brute_force_hausdorff(coarse, bumpy, 120);
    const double at_vertices = vertex_hausdorff(coarse, bumpy);
    EXPECT_LT(at_vertices, 0.5 * brute);
    EXPECT_LT(at_vertices, r.base_to_other.lower);
    expect_bounds(r.base_to_other, brute, r.tolerance);
    // The bump lies in face 1 (the upper-left triangle): its bound is the largest.
    const auto& fu = r.base_to_other.face_upper;
    ASSERT_EQ(fu.size(), 2u);
    EXPECT_GT(fu[1], fu[0]);
    EXPECT_GE(fu[1], brute - eps);
}

TEST(Hausdorff, RandomPairsAgreeWithBruteForce)
{
    struct Case
    {
        TriangleMesh a, b;
    };
    const Case cases[] = {
        {test::radial_noise(shapes::icosphere(1.0, 2), 0.03, 7), shapes::icosphere(1.0, 3)},
        {test::radial_noise(shapes::icosphere(1.0, 1), 0.1, 8),
         test::radial_noise(shapes::icosphere(1.1, 2), 0.05, 9)},
        {shapes::torus(1.0, 0.3, 12, 8), shapes::torus(1.0, 0.3, 30, 14)},
        {translated(shapes::torus(1.0, 0.3, 16, 10), {0.02, -0.03, 0.05}),
         shapes::torus(1.05, 0.25, 24, 12)},
    };
    for (const Case& c : cases) {
        const Comparison cmp(c.a, c.b);
        const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
        std::vector<double> per_face;
        expect_bounds(r.base_to_other, brute_force_hausdorff(c.a, c.b, 10, &per_face), r.tolerance);
        expect_bounds(r.other_to_base, brute_force_hausdorff(c.b, c.a, 6), r.tolerance);
        // Every face's bound covers the samples of that face.
        const auto& fu = r.base_to_other.face_upper;
        ASSERT_EQ(fu.size(), c.a.n_faces());
        for (std::size_t f = 0; f < fu.size(); ++f) {
            EXPECT_GE(fu[f], per_face[f] - eps) << "face " << f;
        }
        EXPECT_LE(*std::max_element(fu.begin(), fu.end()), r.base_to_other.upper);
    }
}

TEST(Hausdorff, CoincidentSurfacesWithOtherTriangulationsAreZero)
{
    // Every sub-triangle edge crosses edges of the other grid: the bound converges only
    // linearly here, the hard case for the subdivision.
    const TriangleMesh a = shapes::plane_grid(7, 5);
    const TriangleMesh b = shapes::plane_grid(10, 13);
    const Comparison cmp(a, b);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    EXPECT_LE(r.base_to_other.lower, eps);
    EXPECT_LE(r.base_to_other.upper, r.tolerance + eps);
    EXPECT_LE(r.other_to_base.upper, r.tolerance + eps);
}

TEST(Hausdorff, SameResultAtAnyThreadCount)
{
    const TriangleMesh a = test::radial_noise(shapes::icosphere(1.0, 3), 0.02, 3);
    const TriangleMesh b = shapes::torus(0.9, 0.4, 40, 20);
    const Comparison one(a, b, 0, 1), two(a, b, 0, 2);
    const hausdorff::Result r1 = hausdorff::compute(one, 1e-4);
    const hausdorff::Result r2 = hausdorff::compute(two, 1e-4);
    for (auto dir : {&hausdorff::Result::base_to_other, &hausdorff::Result::other_to_base}) {
        EXPECT_EQ((r1.*dir).lower, (r2.*dir).lower);
        EXPECT_EQ((r1.*dir).upper, (r2.*dir).upper);
        EXPECT_EQ((r1.*dir).subdivisions, (r2.*dir).subdivisions);
        EXPECT_EQ((r1.*dir).exact_queries, (r2.*dir).exact_queries);
        EXPECT_EQ((r1.*dir).face_upper, (r2.*dir).face_upper);
    }
    // A second run gives the same numbers (the metric is stateless).
    const hausdorff::Result again = hausdorff::compute(one, 1e-4);
    EXPECT_EQ(again.symmetric_upper, r1.symmetric_upper);
    EXPECT_EQ(again.base_to_other.face_upper, r1.base_to_other.face_upper);
}

TEST(Hausdorff, SymmetricIsMaxOfBothDirections)
{
    // A small sphere inside a big one: the directions differ a lot.
    const TriangleMesh a = shapes::icosphere(0.5, 2);
    const TriangleMesh b = translated(shapes::icosphere(1.0, 2), {0.2, 0, 0});
    const Comparison cmp(a, b);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    EXPECT_NE(r.base_to_other.upper, r.other_to_base.upper);
    EXPECT_EQ(r.symmetric_lower, std::max(r.base_to_other.lower, r.other_to_base.lower));
    EXPECT_EQ(r.symmetric_upper, std::max(r.base_to_other.upper, r.other_to_base.upper));
    // The reversed comparison swaps the directions; its tolerance is relative to its own base.
    const hausdorff::Result rev = hausdorff::compute(cmp.reversed(), 1e-4);
    EXPECT_NEAR(rev.base_to_other.lower, r.other_to_base.lower, r.tolerance + rev.tolerance);
    EXPECT_NEAR(rev.other_to_base.upper, r.base_to_other.upper, r.tolerance + rev.tolerance);
}

TEST(Hausdorff, TolerancesScaleWithTheBaseDiagonal)
{
    const TriangleMesh a = shapes::icosphere(2.0, 1);
    const TriangleMesh b = shapes::icosphere(2.0, 3);
    const Comparison cmp(a, b);
    const hausdorff::Result coarse = hausdorff::compute(cmp, 1e-2);
    const hausdorff::Result fine = hausdorff::compute(cmp, 1e-6);
    EXPECT_DOUBLE_EQ(coarse.tolerance, 1e-2 * cmp.diagonal());
    EXPECT_LE(coarse.base_to_other.upper - coarse.base_to_other.lower, coarse.tolerance + eps);
    EXPECT_LE(fine.base_to_other.upper - fine.base_to_other.lower, fine.tolerance + eps);
    EXPECT_LE(fine.base_to_other.subdivisions, 100000u);
    // Both are proven intervals of the same number.
    EXPECT_LE(fine.base_to_other.lower, coarse.base_to_other.upper + eps);
    EXPECT_LE(coarse.base_to_other.lower, fine.base_to_other.upper + eps);
}

TEST(Hausdorff, DegenerateAndNonManifoldFacesAreUsedAsTheyAre)
{
    // clang-format off
    TriangleMesh s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.3},
                   {0.5, 0.5, 0.5},          // fin on edge 1-2 (three faces there)
                   {2, 0, 0}, {3, 0, 0},     // needle along the x axis
                   {9, 9, 9}};               // unreferenced: not on the surface
    s.faces = {{0, 1, 2}, {1, 3, 2}, {1, 2, 4},
               {1, 5, 6},                    // collinear corners: zero area
               {5, 5, 5}};                   // one point
    // clang-format on
    const TriangleMesh other = translated(shapes::plane_grid(12, 4, 1.0), {-0.2, -0.3, 0.05});
    const Comparison cmp(s, other);
    const hausdorff::Result r = hausdorff::compute(cmp, 1e-4);
    expect_bounds(r.base_to_other, brute_force_hausdorff(s, other, 40), r.tolerance);
    expect_bounds(r.other_to_base, brute_force_hausdorff(other, s, 12), r.tolerance);
    EXPECT_LT(r.base_to_other.upper, 5.0);  // the unreferenced vertex is 9+ away
}

TEST(Hausdorff, LocatedVerticesAgreeWithExactPairs)
{
    // The vertex pass without pairs (descent + exact queries where needed) against all-exact
    // pairs: both intervals are proven, so they overlap, and both meet the tolerance.
    const TriangleMesh fine = test::radial_noise(shapes::icosphere(1.0, 4), 0.01, 21);
    const TriangleMesh coarse = shapes::icosphere(1.02, 2);
    const TriangleBvh index(coarse);
    const ClosestPoints pairs = index.closest_all(fine.positions, 1);
    const hausdorff::Settings s{.tolerance = 1e-5, .threads = 2};
    const hausdorff::OneSided exact = hausdorff::one_sided(fine, index, pairs, s);
    const hausdorff::OneSided located = hausdorff::one_sided(fine, index, {}, s);
    for (const auto* h : {&exact, &located}) {
        EXPECT_TRUE(h->converged);
        EXPECT_LE(h->upper - h->lower, s.tolerance + eps);
    }
    EXPECT_LE(exact.lower, located.upper + eps);
    EXPECT_LE(located.lower, exact.upper + eps);
    EXPECT_LT(located.exact_queries, fine.n_vertices() / 4);  // most vertices needed none
    // Every vertex distance is below the proven upper bound.
    double vertex_max = 0;
    for (const ClosestPoint& c : pairs) {
        vertex_max = std::max(vertex_max, c.distance);
    }
    EXPECT_LE(vertex_max, located.upper + eps);
    EXPECT_GE(located.lower, vertex_max - s.tolerance - eps);
}

TEST(Hausdorff, PendingLimitStopsWithValidBounds)
{
    // A coarse sphere over a bumpy one with a tiny tolerance and room for 8 pending
    // sub-triangles: refinement stops early, the interval is wider but still holds.
    const TriangleMesh coarse = shapes::icosphere(1.0, 1);
    const TriangleMesh bumpy = test::radial_noise(shapes::icosphere(1.0, 3), 0.05, 4);
    const TriangleBvh index(bumpy);
    const ClosestPoints pairs = index.closest_all(coarse.positions, 1);
    hausdorff::Settings s{.tolerance = 1e-9, .threads = 1, .max_pending = 8};
    const hausdorff::OneSided h = hausdorff::one_sided(coarse, index, pairs, s);
    EXPECT_FALSE(h.converged);
    EXPECT_GT(h.upper - h.lower, s.tolerance);
    const double brute = brute_force_hausdorff(coarse, bumpy, 12);
    EXPECT_LE(brute, h.upper + eps);
    EXPECT_LE(h.lower, brute + 1e-3);  // lower is a real distance: at most h (~ brute)
}

TEST(Hausdorff, RejectsMismatchedPairs)
{
    const TriangleMesh a = shapes::icosphere(1.0, 1);
    const TriangleBvh index(a);
    const ClosestPoints too_few(3, ClosestPoint{});
    EXPECT_THROW(hausdorff::one_sided(a, index, too_few, {.tolerance = 1e-3}), InvalidInputError);
    const Comparison cmp(a, a);
    EXPECT_THROW(hausdorff::compute(cmp, -1.0), InvalidInputError);
    EXPECT_THROW(hausdorff::compute(cmp, 0.0), InvalidInputError);
    EXPECT_THROW(hausdorff::compute(cmp, std::nan("")), InvalidInputError);
}

TEST(Hausdorff, CancelledByProgress)
{
    const TriangleMesh a = shapes::icosphere(1.0, 2);
    const TriangleMesh b = shapes::torus();
    const Comparison cmp(a, b);
    Progress stop([](double, std::string_view) { return false; });
    EXPECT_THROW(hausdorff::compute(cmp, 1e-4, stop), Cancelled);
}

TEST(MortonBvh, SameDistancesAsCoreBvh)
{
    // Exactness: the light index answers with core's distance, with and without a search
    // radius, for points near and far, on a mesh with degenerate faces too.
    TriangleMesh m = test::radial_noise(shapes::torus(1.0, 0.3, 30, 12), 0.05, 2);
    m.faces.push_back({0, 0, 1});
    m.faces.push_back({2, 3, 3});
    const TriangleBvh core(m);
    const hausdorff::MortonBvh light(m);
    EXPECT_LT(light.memory_bytes(), core.memory_bytes());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng) * 0.4};
        const ClosestPoint a = core.closest(p);
        const ClosestPoint b = light.closest(p);
        ASSERT_NE(b.face, no_face);
        EXPECT_EQ(a.distance, b.distance);
        // A radius at the distance finds it; a smaller one finds nothing.
        EXPECT_EQ(light.closest(p, a.distance).distance, a.distance);
        EXPECT_EQ(light.closest(p, a.distance * 0.999).face, no_face);
    }
    // One face: the whole tree is a single leaf.
    TriangleMesh one;
    one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    one.faces = {{0, 1, 2}};
    EXPECT_NEAR(hausdorff::MortonBvh(one).closest({0.2, 0.2, 0.5}).distance, 0.5, eps);
}

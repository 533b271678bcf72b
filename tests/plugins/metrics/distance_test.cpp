// SPDX-License-Identifier: MIT
#include "distance.h"

#include <random>

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include "meshdiff/shapes.h"

using namespace meshdiff;

namespace {

TriangleMesh translated(TriangleMesh m, const Vec3& d)
{
    for (auto& p : m.positions) {
        p += d;
    }
    return m;
}

// Independent brute force: closest point over every triangle, projecting onto the plane and
// falling back to the edges.
double brute(const TriangleMesh& m, const Vec3& p)
{
    double best = HUGE_VAL;
    auto seg = [&](const Vec3& s, const Vec3& t) {
        const Vec3 d = t - s;
        const double u = std::clamp(dot(p - s, d) / dot(d, d), 0.0, 1.0);
        return norm(p - (s + u * d));
    };
    for (const Face& f : m.faces) {
        const Vec3 &a = m.positions[f[0]], &b = m.positions[f[1]], &c = m.positions[f[2]];
        best = std::min({best, seg(a, b), seg(b, c), seg(c, a)});
        const Vec3 n = cross(b - a, c - a);
        const Vec3 q = p - (dot(p - a, n) / dot(n, n)) * n;
        if (dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
            dot(cross(a - c, q - c), n) >= 0) {
            best = std::min(best, norm(p - q));
        }
    }
    return best;
}

}  // namespace

TEST(Distance, MeshAgainstItselfIsZero)
{
    const auto m = shapes::torus();
    const Comparison cmp(m, m);
    const auto d = distance::exact_distance(cmp, NormalCheck::Count);
    for (double v : d.unsigned_distance) {
        EXPECT_EQ(v, 0.0);
    }
    EXPECT_EQ(d.normals_opposite, 0u);
}

TEST(Distance, ShiftedPlaneGivesTheShiftEverywhere)
{
    const auto a = shapes::plane_grid(20, 20);
    const auto b = translated(shapes::plane_grid(7, 5), {0, 0, 0.125});
    const Comparison cmp(a, b);
    const auto d = distance::exact_distance(cmp, NormalCheck::Count);
    for (std::size_t v = 0; v < a.n_vertices(); ++v) {
        EXPECT_NEAR(d.unsigned_distance[v], 0.125, 1e-15);
        EXPECT_NEAR(d.signed_distance[v], -0.125, 1e-15);  // below OTHER's up-facing normal
    }
}

TEST(Distance, ConcentricSpheresMatchBruteForce)
{
    const auto a = shapes::icosphere(1.0, 3);
    const auto b = shapes::uv_sphere(1.2, 17, 9);
    const Comparison cmp(a, b);
    const auto d = distance::exact_distance(cmp, NormalCheck::Count);
    for (std::size_t v = 0; v < a.n_vertices(); ++v) {
        const double want = brute(b, a.positions[v]);
        EXPECT_LE(std::abs(d.unsigned_distance[v] - want), 1e-12 * want);
        EXPECT_LT(d.signed_distance[v], 0);  // inside OTHER
    }
}

TEST(Distance, SameNumbersAtAnyThreadCount)
{
    const auto a = shapes::icosphere(1.0, 4);
    const auto b = shapes::torus(0.8, 0.4, 30, 15);
    const Comparison one(a, b, 7, 1), two(a, b, 7, 2);
    EXPECT_EQ(distance::exact_distance(one, NormalCheck::Count).unsigned_distance,
              distance::exact_distance(two, NormalCheck::Count).unsigned_distance);
    EXPECT_EQ(distance::montecarlo_distance(one, 5000, 7).unsigned_distance,
              distance::montecarlo_distance(two, 5000, 7).unsigned_distance);
}

TEST(Distance, MonteCarloConvergesToExactFromAbove)
{
    const auto a = shapes::icosphere(1.0, 2);
    const auto b = shapes::icosphere(1.1, 3);
    const Comparison cmp(a, b, 3);
    const auto exact = distance::exact_distance(cmp, NormalCheck::Count).unsigned_distance;
    double previous = HUGE_VAL;
    for (std::int64_t n : {1000, 10000, 100000}) {
        const auto mc = distance::montecarlo_distance(cmp, n, 3).unsigned_distance;
        double worst = 0;
        for (std::size_t v = 0; v < mc.size(); ++v) {
            EXPECT_GE(mc[v], exact[v] - 1e-15);
            worst = std::max(worst, mc[v] - exact[v]);
        }
        EXPECT_LT(worst, previous);
        previous = worst;
    }
    EXPECT_LT(previous, 0.01);
}

TEST(Distance, NormalCheckCountsAndRejectsAFlippedSheet)
{
    // Two parallel sheets facing opposite ways, 0.01 apart, and BASE 0.004 above the lower
    // one: the closest surface faces away, the agreeing one is 0.006 away.
    const auto base = translated(shapes::plane_grid(4, 4), {0, 0, 0.004});
    TriangleMesh other = shapes::plane_grid(6, 6);
    const auto upper = translated(shapes::plane_grid(6, 6), {0, 0, 0.01});
    const auto n = static_cast<std::uint32_t>(other.positions.size());
    for (auto& f : other.faces) {
        std::swap(f[1], f[2]);  // the lower sheet faces down
    }
    for (const Vec3& p : upper.positions) {
        other.positions.push_back(p);
    }
    for (const Face& f : upper.faces) {
        other.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
    }
    const Comparison cmp(base, other);
    const auto counted = distance::exact_distance(cmp, NormalCheck::Count);
    EXPECT_EQ(counted.normals_opposite, base.n_vertices());
    EXPECT_NEAR(counted.unsigned_distance[0], 0.004, 1e-15);
    const auto rejected = distance::exact_distance(cmp, NormalCheck::Reject);
    EXPECT_EQ(rejected.normals_opposite, 0u);
    EXPECT_NEAR(rejected.unsigned_distance[0], 0.006, 1e-15);
}

TEST(Distance, RigidMotionAndScaling)
{
    const auto a = shapes::icosphere(1.0, 3);
    const auto b = shapes::torus(0.9, 0.3, 24, 12);
    const auto d0 =
        distance::exact_distance(Comparison(a, b), NormalCheck::Count).unsigned_distance;
    // Rotate 90 degrees about z and translate both; scale both by 2.5.
    auto move = [](TriangleMesh m, double s) {
        for (auto& p : m.positions) {
            p = Vec3{-p.y, p.x, p.z} * s + Vec3{3, -2, 1};
        }
        return m;
    };
    const auto a1 = move(a, 1), b1 = move(b, 1), a2 = move(a, 2.5), b2 = move(b, 2.5);
    const auto d1 =
        distance::exact_distance(Comparison(a1, b1), NormalCheck::Count).unsigned_distance;
    const auto d2 =
        distance::exact_distance(Comparison(a2, b2), NormalCheck::Count).unsigned_distance;
    for (std::size_t v = 0; v < d0.size(); ++v) {
        EXPECT_NEAR(d1[v], d0[v], 1e-12);
        EXPECT_NEAR(d2[v], 2.5 * d0[v], 1e-12);
    }
}

TEST(Distance, SignedDistanceSignIsTheWindingNumberSideOnAClosedMesh)
{
    const TriangleMesh torus = shapes::torus(1.0, 0.45, 10, 3);
    // BASE: tiny triangles at points near the torus's vertices and edges, so that many closest
    // points lie on edges and vertices, inside and outside.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> off(-0.06, 0.06), u(0, 1);
    std::uniform_int_distribution<std::size_t> pick(0, torus.n_vertices() - 1);
    TriangleMesh base;
    for (int i = 0; i < 3000; ++i) {
        const Vec3& a = torus.positions[pick(rng)];
        const Vec3& b = torus.positions[pick(rng)];
        const Vec3 p =
            (u(rng) < 0.5 ? a : a + 0.1 * u(rng) * (b - a)) + Vec3{off(rng), off(rng), off(rng)};
        const auto v = static_cast<std::uint32_t>(base.positions.size());
        base.positions.push_back(p);
        base.positions.push_back(p + Vec3{1e-7, 0, 0});
        base.positions.push_back(p + Vec3{0, 1e-7, 0});
        base.faces.push_back({v, v + 1, v + 2});
    }
    const Comparison cmp(base, torus, 0, 2);
    const distance::DistanceFields d = distance::exact_distance(cmp, NormalCheck::Count);
    std::size_t checked = 0;
    for (std::size_t v = 0; v < base.n_vertices(); ++v) {
        if (!(d.unsigned_distance[v] > 1e-9)) {
            continue;
        }
        ++checked;
        const bool inside = test::winding_number(torus, base.positions[v]) > 0.5;
        EXPECT_EQ(d.signed_distance[v] < 0, inside) << "vertex " << v;
    }
    EXPECT_GT(checked, 8000u);
}

TEST(Distance, MeshAgainstItselfHasNoOppositeNormals)
{
    for (const TriangleMesh& m :
         {shapes::torus(1.0, 0.45, 10, 3), shapes::cube(1.0, 3), shapes::icosphere(1.0, 2)}) {
        const Comparison cmp(m, m, 0, 2);
        EXPECT_EQ(distance::exact_distance(cmp, NormalCheck::Count).normals_opposite, 0u);
        EXPECT_EQ(distance::exact_distance(cmp, NormalCheck::Reject).normals_opposite, 0u);
    }
}

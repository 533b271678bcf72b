// SPDX-License-Identifier: MIT
#include "meshdiff/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "closest_point_oracle.h"
#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;
using test::brute_triangle_distance;
using test::expect_rel;

namespace {

// The smallest closest_point_on_triangle distance over every face: what the BVH must return
// bit for bit, whatever it prunes.
double brute_mesh_exact(const TriangleMesh& m, const Vec3& p)
{
    double best = HUGE_VAL;
    for (const Face& f : m.faces) {
        best = std::min(best, closest_point_on_triangle(p, m.positions[f[0]], m.positions[f[1]],
                                                        m.positions[f[2]])
                                  .distance);
    }
    return best;
}

double brute_mesh(const TriangleMesh& m, const Vec3& p)
{
    double best = HUGE_VAL;
    for (const Face& f : m.faces) {
        best = std::min(best, brute_triangle_distance(p, m.positions[f[0]], m.positions[f[1]],
                                                      m.positions[f[2]]));
    }
    return best;
}

// Two trees of m built on different thread counts: the same size, the same answers at `n`
// random points in [-extent, extent]^3, and those answers bit-equal to brute force.
void expect_same_trees_exact(const TriangleMesh& m, const TriangleBvh& one, const TriangleBvh& two,
                             std::uint64_t seed, double extent, int n)
{
    EXPECT_EQ(one.memory_bytes(), two.memory_bytes());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    for (int i = 0; i < n; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        const ClosestPoint a = one.closest(p), b = two.closest(p);
        ASSERT_EQ(a.face, b.face);
        ASSERT_EQ(a.distance, b.distance);
        ASSERT_EQ(a.distance, brute_mesh_exact(m, p));
    }
}

}  // namespace

TEST(TriangleBvh, AgreesWithBruteForceOnRandomQueries)
{
    TriangleMesh m = shapes::torus(1.0, 0.35, 40, 20);
    // Add a zero-area and a needle triangle so the index handles them too.
    const auto n = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({3, 0, 0});
    m.positions.push_back({3, 1, 0});
    m.positions.push_back({3, 0.5, 0});
    m.positions.push_back({3, 0.5, 1e-10});
    m.faces.push_back({n, n + 1, n + 2});
    m.faces.push_back({n, n + 1, n + 3});
    const TriangleBvh bvh(m);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-4, 4);
    for (int i = 0; i < 3000; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng) * 0.5};
        const auto r = bvh.closest(p);
        expect_rel(r.distance, brute_mesh(m, p));
        ASSERT_NE(r.face, no_face);
        // The point from the barycentrics lies at the measured distance.
        EXPECT_NEAR(norm(r.point(m) - p), r.distance, 1e-12);
    }
    // Far away and exactly on vertices.
    expect_rel(bvh.closest({1000, 0, 0}).distance, brute_mesh(m, {1000, 0, 0}));
    for (std::size_t v = 0; v < m.n_vertices(); v += 17) {
        EXPECT_EQ(bvh.closest(m.positions[v]).distance, 0.0);
    }
}

TEST(TriangleBvh, PointsOnEdgesHaveZeroDistance)
{
    const TriangleMesh m = shapes::icosphere(1.0, 3);
    const TriangleBvh bvh(m);
    for (std::size_t f = 0; f < m.n_faces(); f += 7) {
        const Vec3 mid = 0.5 * (m.positions[m.faces[f][0]] + m.positions[m.faces[f][1]]);
        EXPECT_LT(bvh.closest(mid).distance, 1e-15);
    }
}

TEST(TriangleBvh, SameAnswersAtAnyThreadCount)
{
    const TriangleMesh m = shapes::icosphere(1.0, 4);
    std::vector<Vec3> q;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 20000; ++i) {
        q.push_back({u(rng), u(rng), u(rng)});
    }
    const TriangleBvh bvh(m);
    const auto one = bvh.closest_all(q, 1);
    const auto two = bvh.closest_all(q, 2);
    const auto all = bvh.closest_all(q, 0);
    for (std::size_t i = 0; i < q.size(); ++i) {
        ASSERT_EQ(one[i].distance, two[i].distance);
        ASSERT_EQ(one[i].face, two[i].face);
        ASSERT_EQ(one[i].face, all[i].face);
    }
}

TEST(TriangleBvh, FilteredQueryAndMaxDistance)
{
    const TriangleMesh m = shapes::plane_grid(4, 4, 1.0);
    const TriangleBvh bvh(m);
    EXPECT_EQ(bvh.closest({0.5, 0.5, 3}, 2.0).face, no_face);
    const auto r = bvh.closest_if({0.1, 0.1, 0}, [](std::uint32_t f) { return f == 31; });
    EXPECT_EQ(r.face, 31u);
}

TEST(TriangleBvh, FloatBoxesStayExactFarFromTheOrigin)
{
    // Float boxes around a small mesh far from the origin: rounding to float is coarser than the
    // triangles there, so only the query's safety margin keeps the answer exact.
    TriangleMesh m = shapes::icosphere(1e-3, 3);
    for (Vec3& p : m.positions) {
        p = p + Vec3{1e5, -2e5, 3e4};
    }
    const TriangleBvh bvh(m);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-2e-3, 2e-3);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = Vec3{1e5, -2e5, 3e4} + Vec3{u(rng), u(rng), u(rng)};
        EXPECT_EQ(bvh.closest(p).distance, brute_mesh_exact(m, p)) << i;
    }
}

TEST(TriangleBvh, HintNeverChangesTheAnswer)
{
    const TriangleMesh m = shapes::plane_grid(8, 8, 1.0);
    const TriangleBvh bvh(m);
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<std::uint32_t> face(0,
                                                      static_cast<std::uint32_t>(m.n_faces() - 1));
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    for (int i = 0; i < 2000; ++i) {
        // Half the queries above grid vertices, where several faces tie: the lowest index wins.
        Vec3 p{u(rng), u(rng), u(rng)};
        if (i % 2 == 0) {
            p.x = std::round(p.x * 8) / 8;
            p.y = std::round(p.y * 8) / 8;
        }
        const ClosestPoint plain = bvh.closest(p);
        const ClosestPoint hinted = bvh.closest_from(p, face(rng));
        ASSERT_EQ(plain.face, hinted.face) << i;
        ASSERT_EQ(plain.distance, hinted.distance) << i;
        ASSERT_EQ(plain.bary, hinted.bary) << i;
        std::uint32_t lowest = no_face;
        for (std::uint32_t f = 0; f < m.n_faces(); ++f) {
            const Face& t = m.faces[f];
            const auto c = closest_point_on_triangle(p, m.positions[t[0]], m.positions[t[1]],
                                                     m.positions[t[2]]);
            if (c.distance == plain.distance) {
                lowest = std::min(lowest, f);
            }
        }
        ASSERT_EQ(plain.face, lowest) << i;
    }
    EXPECT_THROW(bvh.closest_from({0, 0, 0}, static_cast<std::uint32_t>(m.n_faces())),
                 InvalidInputError);
}

TEST(TriangleBvh, ParallelBuildAgreesWithBruteForce)
{
    // 20480 faces: above the size where the build splits into subtrees built in parallel.
    const TriangleMesh m = shapes::icosphere(1.0, 5);
    const TriangleBvh one(m, 1), two(m, 2);
    expect_same_trees_exact(m, one, two, 11, 1.3, 400);
}

TEST(TriangleBvh, LongRangesBinnedAndPartitionedInPiecesAgreeWithBruteForce)
{
    // 327680 faces: the top levels (ranges of 2^17 faces and more) are binned and partitioned
    // in parallel pieces, and the tree must not depend on the thread count.
    const TriangleMesh m = shapes::icosphere(1.0, 7);
    const TriangleBvh one(m, 1), two(m, 2);
    expect_same_trees_exact(m, one, two, 12, 1.2, 40);
    // Vertices of the mesh itself: distance 0, the lowest of the tied faces around them.
    for (std::size_t v = 0; v < m.n_vertices(); v += 9973) {
        const ClosestPoint a = two.closest(m.positions[v]);
        EXPECT_EQ(a.distance, 0.0);
        std::uint32_t lowest = no_face;
        for (std::size_t f = 0; f < m.n_faces() && lowest == no_face; ++f) {
            for (const std::uint32_t c : m.faces[f]) {
                if (c == v) {
                    lowest = static_cast<std::uint32_t>(f);
                }
            }
        }
        EXPECT_EQ(a.face, lowest);
    }
}

TEST(TriangleBvh, EveryLeafSizeGivesTheSameAnswers)
{
    const TriangleMesh m = shapes::torus(1.0, 0.3, 40, 24);
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.4, 1.4);
    std::vector<Vec3> q(300);
    for (Vec3& p : q) {
        p = {u(rng), u(rng), 0.5 * u(rng)};
    }
    q.insert(q.end(), m.positions.begin(), m.positions.begin() + 200);  // ties on vertices
    const ClosestPoints want = TriangleBvh(m, 1, 4).closest_all(q, 1);
    for (int leaf = 1; leaf <= 7; ++leaf) {
        const TriangleBvh bvh(m, 2, leaf);
        const ClosestPoints got = bvh.closest_all(q, 2);
        for (std::size_t i = 0; i < q.size(); ++i) {
            ASSERT_EQ(got[i].face, want[i].face) << "leaf size " << leaf << ", query " << i;
            ASSERT_EQ(got[i].distance, want[i].distance);
            if (i < 40) {
                ASSERT_EQ(got[i].distance, brute_mesh_exact(m, q[i]));
            }
        }
    }
    EXPECT_THROW(TriangleBvh(m, 1, 0), InvalidInputError);
    EXPECT_THROW(TriangleBvh(m, 1, 8), InvalidInputError);
}

TEST(TriangleBvh, RegularThinAndZeroAreaFacesInLeavesMatchTheTriangleRoutine)
{
    // Leaves mark regular triangles so that their test skips the classification: a mesh of
    // regular, needle, cap and zero-area faces must give closest_point_on_triangle's answers
    // bit for bit.
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-1, 1);
    TriangleMesh m;
    for (int i = 0; i < 600; ++i) {
        const Vec3 a{u(rng), u(rng), u(rng)};
        Vec3 b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
        switch (i % 4) {
            case 1:  // needle: c a hair off the segment ab
                c = a + 0.5 * (b - a) + Vec3{1e-9, 0, 0};
                break;
            case 2:  // zero area: c on the segment ab
                c = a + 0.25 * (b - a);
                break;
            case 3:  // cap: c nearly on the line through a and b, beyond b
                c = a + 2.0 * (b - a) + Vec3{0, 1e-8, 0};
                break;
            default:
                break;
        }
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, c});
        m.faces.push_back({base, base + 1, base + 2});
    }
    std::vector<Vec3> q(400);
    for (Vec3& p : q) {
        p = {1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};
    }
    const ClosestPoints got = TriangleBvh(m, 2, 2).closest_all(q, 2);
    for (std::size_t i = 0; i < q.size(); ++i) {
        ASSERT_EQ(got[i].distance, brute_mesh_exact(m, q[i])) << "query " << i;
        const Face& f = m.faces[got[i].face];
        const ClosestPoint want = closest_point_on_triangle(q[i], m.positions[f[0]],
                                                            m.positions[f[1]], m.positions[f[2]]);
        ASSERT_EQ(got[i].bary, want.bary);
    }
}

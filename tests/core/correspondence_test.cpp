// SPDX-License-Identifier: MIT
#include "meshdiff/correspondence.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/pseudo_normal.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;

namespace {

// One triangle of OTHER with corners at distance 0, 1, 1 from q = corner 0 + tiny offset.
TriangleMesh one_triangle()
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.faces = {{0, 1, 2}};
    return m;
}

ClosestPoint pair_at(double u, double v)
{
    ClosestPoint c;
    c.face = 0;
    c.bary = {1 - u - v, u, v};
    c.distance = 0;
    return c;
}

}  // namespace

TEST(Transfer, BarycentricMixesTheCorners)
{
    const auto m = one_triangle();
    const auto out =
        transfer({1, 2, 4}, m, ClosestPoints{pair_at(0.25, 0.5)}, Transfer::Barycentric, 0);
    EXPECT_DOUBLE_EQ(out[0], 0.25 * 1 + 0.25 * 2 + 0.5 * 4);
}

TEST(Transfer, InfluenceDropsFarCornersAndRenormalises)
{
    const auto m = one_triangle();
    // q = (0.1, 0): corners at 0.1, 0.9 and ~1.005. Radius 0.95 keeps corners 0 and 1.
    const auto q = pair_at(0.1, 0.0);
    const auto out = transfer({1, 2, 4}, m, ClosestPoints{q}, Transfer::Influence, 0.95);
    EXPECT_DOUBLE_EQ(out[0], 0.9 * 1 + 0.1 * 2);
    // A radius smaller than every corner distance: the nearest corner's value.
    EXPECT_DOUBLE_EQ(
        transfer({1, 2, 4}, m, ClosestPoints{pair_at(0.3, 0.3)}, Transfer::Influence, 0.01)[0],
        1.0);
}

TEST(Transfer, InfiniteValueAtAnIgnoredCornerDoesNotLeak)
{
    const auto m = one_triangle();
    const double inf = HUGE_VAL;
    EXPECT_DOUBLE_EQ(
        transfer({1, 2, inf}, m, ClosestPoints{pair_at(0.1, 0.0)}, Transfer::Influence, 0.95)[0],
        1.1);
}

TEST(PairValues, IdentityGivesZeroDifference)
{
    const auto m = shapes::icosphere(1, 2);
    const Comparison cmp(m, m);
    ParamSet params(pair_param_specs());
    std::vector<double> f(m.n_vertices());
    for (std::size_t i = 0; i < f.size(); ++i) {
        f[i] = m.positions[i].x * 3 + m.positions[i].z;
    }
    const auto p = pair_values(cmp, f, f, params);
    for (double d : p.difference) {
        EXPECT_EQ(d, 0.0);
    }
    params.set("difference", std::string("signed"));
    EXPECT_EQ(pair_values(cmp, f, f, params).other, f);
}

TEST(PairValues, OverflowedOrUndefinedOperandsGiveOverflowedOrUndefinedDifferences)
{
    // A mesh against itself (every pair its own vertex) with MAX = 100: the Stats of the
    // difference must count every vertex whose operands overflowed, never a finite value made
    // from two overflowed ones.
    const auto m = shapes::icosphere(1, 1);
    const Comparison cmp(m, m, 0, 1, 100.0);
    ParamSet params(pair_param_specs());
    params.set("difference", std::string("signed"));
    std::vector<double> a(m.n_vertices(), 1.0), b(m.n_vertices(), 1.0);
    a[0] = 1e4, b[0] = 1.0001e4;  // both overflowed, close together
    a[1] = 1e4;                   // one overflowed
    a[2] = std::nan(""), b[2] = 5;
    a[3] = HUGE_VAL, b[3] = HUGE_VAL;  // inf - inf
    b[4] = -HUGE_VAL;
    const auto p = pair_values(cmp, a, b, params);
    EXPECT_GT(std::abs(p.difference[0]), 100.0);
    EXPECT_TRUE(std::isfinite(p.difference[0]));
    EXPECT_GT(p.difference[1], 100.0);
    EXPECT_TRUE(std::isnan(p.difference[2]));
    EXPECT_TRUE(std::isnan(p.difference[3]));
    EXPECT_TRUE(std::isnan(p.difference[4]));
    EXPECT_EQ(p.difference[5], 0.0);
    const Stats st = summarize(p.difference, {}, cmp.overflow_threshold());
    EXPECT_EQ(st.overflow, 2u);
    EXPECT_EQ(st.nonfinite, 3u);
    EXPECT_EQ(st.count, m.n_vertices() - 5);
    EXPECT_EQ(st.max, 0.0);
}

TEST(Transfer, AnOverflowedCornerKeepsTheMixOverflowed)
{
    const auto m = one_triangle();
    // Weight 0.01 on a corner of 1e12: the plain mix (1e10) would pass under MAX = 3.4e10.
    const auto out =
        transfer({1, 1e12, 1}, m, ClosestPoints{pair_at(0.01, 0.0)}, Transfer::Barycentric, 0);
    EXPECT_GT(out[0], default_overflow_threshold);
}

TEST(Comparison, ReversedSharesTheMeshesTheOtherWayRound)
{
    const auto a = shapes::icosphere(1, 2);
    const auto b = shapes::icosphere(1.1, 1);
    const Comparison cmp(a, b);
    const Comparison& rev = cmp.reversed();
    EXPECT_EQ(&rev.base(), &b);
    EXPECT_EQ(&rev.other(), &a);
    EXPECT_EQ(&rev.reversed(), &rev.reversed());
    EXPECT_EQ(rev.pairs().size(), b.n_vertices());
    EXPECT_EQ(&cmp.other_index(), &rev.base_index());
    for (const auto& p : rev.pairs()) {
        EXPECT_NEAR(p.distance, 0.1, 0.02);
    }
}

TEST(NormalCheck, CountWithoutStoredNormalsEqualsTheCountFromVertexNormals)
{
    // A torus against a rotated, slightly larger one whose faces in one half are flipped: about
    // half of the pairs face away. The count that never stores the base's normals must be the
    // one from vertex_normals, and its scratch must not decide anything (it starts dirty).
    const TriangleMesh base = shapes::torus(1.0, 0.3, 400, 200);  // 80k: split by vertex range
    TriangleMesh other = shapes::torus(1.02, 0.31, 37, 21);
    for (std::size_t f = 0; f < other.n_faces(); ++f) {
        if (other.positions[other.faces[f][0]].x > 0.05) {
            std::swap(other.faces[f][1], other.faces[f][2]);
        }
    }
    const TriangleBvh index(other, 1);
    const ClosestPoints pairs = index.closest_all(base.positions, 2);
    const MeshAdjacency adjacency(other);
    const PairNormals normals(pairs, adjacency, 2);
    const std::size_t want = count_normals_opposite(normals, vertex_normals(base), 2);
    std::vector<double> scratch(7, -1.0);
    for (int threads : {1, 2, 0}) {
        EXPECT_EQ(count_normals_opposite(base, normals, scratch, threads), want) << threads;
    }
    EXPECT_GT(want, base.n_vertices() / 3);
    EXPECT_LT(want, 2 * base.n_vertices() / 3);
    EXPECT_EQ(scratch.size(), base.n_vertices());
    ClosestPoints short_pairs(pairs.begin(), pairs.begin() + 5);
    const PairNormals short_normals(short_pairs, adjacency, 1);
    EXPECT_THROW(count_normals_opposite(base, short_normals, scratch), InvalidInputError);
}

namespace {

// Two flat triangles on a long edge 0-1 (length 10): far corners 2 and 3 are each 0.5 from the
// edge's midpoint, much nearer than its ends (5 away), with values that differ.
TriangleMesh long_edge_pair()
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {10, 0, 0}, {5, 0.5, 0}, {5, -0.5, 0}};
    m.faces = {{0, 1, 2}, {1, 0, 3}};
    return m;
}

}  // namespace

TEST(Transfer, InfluenceOnAnEdgeStandsInWithAnEdgeCornerWhicheverFaceCameBack)
{
    const TriangleMesh m = long_edge_pair();
    const std::vector<double> values = {1, 2, 100, -100};
    // q on the edge at x = 4 (nearer corner 0), from above: the query may return either face.
    const Vec3 p{4, 0, 1};
    ClosestPoints through(2);
    for (std::uint32_t f = 0; f < 2; ++f) {
        const Face& t = m.faces[f];
        through[f] =
            closest_point_on_triangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
        through[f].face = f;
        ASSERT_NEAR(through[f].distance, 1.0, 1e-15);
    }
    // No corner within 0.1 of q: the nearest corner of the edge, vertex 0 (4 away, where the
    // far corners are 1.1 away), never the far corner of the face that came back.
    const auto out = transfer(values, m, through, Transfer::Influence, 0.1);
    EXPECT_DOUBLE_EQ(out[0], 1.0);
    EXPECT_DOUBLE_EQ(out[1], 1.0);
    // With the radius over the edge's ends, the barycentric mix of the edge (same both ways).
    const auto wide = transfer(values, m, through, Transfer::Influence, 20);
    EXPECT_DOUBLE_EQ(wide[0], 0.6 * 1 + 0.4 * 2);
    EXPECT_NEAR(wide[1], wide[0], 1e-15);
}

TEST(Transfer, InfluenceAtAVertexReadsThatVertex)
{
    const TriangleMesh m = long_edge_pair();
    const std::vector<double> values = {1, 2, 100, -100};
    // Beyond corner 1 along the edge: q is corner 1 itself, in both faces.
    const Vec3 p{11, 0, 0.5};
    for (std::uint32_t f = 0; f < 2; ++f) {
        const Face& t = m.faces[f];
        ClosestPoint q =
            closest_point_on_triangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
        q.face = f;
        EXPECT_DOUBLE_EQ(transfer(values, m, ClosestPoints{q}, Transfer::Influence, 1e-3)[0], 2.0);
    }
}

TEST(Transfer, ComparisonPairsOnEdgesAndVerticesMatchTheRule)
{
    // BASE vertices right above OTHER's edges and vertices (a grid against the same grid
    // lifted): every pair lies on an edge or at a vertex, and the transferred value must be
    // that of an edge corner, for every pair.
    const TriangleMesh other = shapes::plane_grid(4, 4, 1.0);  // dyadic coordinates: exact
    TriangleMesh base = other;
    std::vector<Vec3> extra;
    for (const Face& f : other.faces) {
        extra.push_back(0.5 * (other.positions[f[0]] + other.positions[f[1]]));
    }
    for (Vec3& p : base.positions) {
        p.z += 0.01;
    }
    for (const Vec3& e : extra) {
        base.positions.push_back(e + Vec3{0, 0, 0.01});
    }
    std::vector<double> values(other.n_vertices());
    for (std::size_t v = 0; v < values.size(); ++v) {
        values[v] = static_cast<double>(v * v % 17);
    }
    const Comparison cmp(base, other, 0, 2);
    const auto pairs = cmp.pairs();
    const auto out = transfer(values, other, pairs, Transfer::Influence, 1e-6);
    for (std::size_t v = 0; v < pairs.size(); ++v) {
        const ClosestPoint& q = pairs[v];
        const Face& f = other.faces[q.face];
        const Vec3 at = q.point(other);
        // The nearest corner among those of weight > 0, by brute force.
        double best = HUGE_VAL, want = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = norm(other.positions[f[k]] - at);
            if (q.bary[k] > 0 && d < best) {
                best = d;
                want = values[f[k]];
            }
        }
        EXPECT_EQ(out[v], want) << "vertex " << v;
        // And it is a corner of the edge or vertex q lies on, whatever face came back.
        EXPECT_NE(feature_of(q), FeatureKind::Face) << "vertex " << v;
    }
}

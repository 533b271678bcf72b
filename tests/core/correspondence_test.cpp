// SPDX-License-Identifier: MIT
#include "meshdiff/correspondence.h"

#include <utility>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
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
    const std::vector<Vec3> fn = face_normals(other);
    const std::size_t want = count_normals_opposite(pairs, vertex_normals(base), fn, 2);
    std::vector<double> scratch(7, -1.0);
    for (int threads : {1, 2, 0}) {
        EXPECT_EQ(count_normals_opposite(base, pairs, fn, scratch, threads), want) << threads;
    }
    EXPECT_GT(want, base.n_vertices() / 3);
    EXPECT_LT(want, 2 * base.n_vertices() / 3);
    EXPECT_EQ(scratch.size(), base.n_vertices());
    ClosestPoints short_pairs(pairs.begin(), pairs.begin() + 5);
    EXPECT_THROW(count_normals_opposite(base, short_pairs, fn, scratch), InvalidInputError);
}

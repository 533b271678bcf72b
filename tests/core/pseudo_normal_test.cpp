// SPDX-License-Identifier: MIT
#include "meshdiff/pseudo_normal.h"

#include <random>

#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"
#include "meshdiff/triangle_bvh.h"

using namespace meshdiff;

namespace {

// Points within `band` of a coarse torus (saddles and concave parts: where a face normal at an
// edge or a vertex gives the wrong side), many of whose closest points lie on edges and
// vertices.
std::vector<Vec3> points_near(const TriangleMesh& m, double band, unsigned seed, int n)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1), off(-band, band);
    std::uniform_int_distribution<std::size_t> pick(0, m.n_vertices() - 1);
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) {
        // Near a vertex or an edge on purpose: their Voronoi regions are where it matters.
        const Vec3& a = m.positions[pick(rng)];
        const Vec3& b = m.positions[pick(rng)];
        const Vec3 base = u(rng) < 0.5 ? a : a + 0.1 * u(rng) * (b - a);
        out.push_back(base + Vec3{off(rng), off(rng), off(rng)});
    }
    return out;
}

}  // namespace

TEST(PseudoNormal, FeatureFollowsTheZeroWeights)
{
    ClosestPoint q;
    q.bary = {0.2, 0.3, 0.5};
    EXPECT_EQ(feature_of(q), FeatureKind::Face);
    q.bary = {0.0, 0.3, 0.7};
    EXPECT_EQ(feature_of(q), FeatureKind::Edge);
    q.bary = {0.0, 1.0, 0.0};
    EXPECT_EQ(feature_of(q), FeatureKind::Vertex);
}

TEST(PseudoNormal, CubeCornerAndEdgeNormalsAreTheSymmetricOnes)
{
    const TriangleMesh cube = shapes::cube(2.0, 1);
    const MeshAdjacency adj(cube);
    const std::vector<Vec3> fn = face_normals(cube);
    const TriangleBvh bvh(cube, 1);
    // Beyond a corner and beyond an edge midpoint: the pseudo-normal points along the
    // diagonal, whichever face the query returned.
    const Vec3 corner = bounding_box(cube).max;
    const ClosestPoint at_corner = bvh.closest(corner + Vec3{1, 1, 1});
    ASSERT_EQ(feature_of(at_corner), FeatureKind::Vertex);
    const Vec3 n = normalized(pseudo_normal(adj, fn, at_corner));
    EXPECT_NEAR(n.x, 1 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(n.y, 1 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(n.z, 1 / std::sqrt(3.0), 1e-12);
    const ClosestPoint at_edge = bvh.closest(Vec3{corner.x + 1, corner.y + 1, 0.3});
    ASSERT_EQ(feature_of(at_edge), FeatureKind::Edge);
    const Vec3 e = normalized(pseudo_normal(adj, fn, at_edge));
    EXPECT_NEAR(e.x, 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(e.y, 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(e.z, 0, 1e-12);
    // Without stored face normals: the same bits, at a face, an edge and a corner.
    for (const ClosestPoint& q : {at_corner, at_edge, bvh.closest(Vec3{0.2, 0.3, corner.z + 1})}) {
        const Vec3 stored = pseudo_normal(adj, fn, q), computed = pseudo_normal(adj, q);
        EXPECT_EQ(stored.x, computed.x);
        EXPECT_EQ(stored.y, computed.y);
        EXPECT_EQ(stored.z, computed.z);
    }
    for (std::size_t f = 0; f < cube.n_faces(); ++f) {
        const Vec3 n_f = face_unit_normal(cube, f);
        EXPECT_TRUE(n_f.x == fn[f].x && n_f.y == fn[f].y && n_f.z == fn[f].z) << f;
    }
}

TEST(PseudoNormal, SignMatchesTheWindingNumberOnAClosedTorus)
{
    const TriangleMesh torus = shapes::torus(1.0, 0.45, 10, 3);
    ASSERT_TRUE(test::closed_and_oriented(torus));
    const MeshAdjacency adj(torus);
    const std::vector<Vec3> fn = face_normals(torus);
    const TriangleBvh bvh(torus, 2);
    std::size_t on_features = 0, face_normal_wrong = 0;
    for (const Vec3& p : points_near(torus, 0.08, 7, 20000)) {
        const ClosestPoint q = bvh.closest(p);
        if (!(q.distance > 1e-9)) {
            continue;  // on the surface: no side
        }
        const bool inside = test::winding_number(torus, p) > 0.5;
        const Vec3 d = p - q.point(torus);
        const bool pseudo_outside = dot(d, pseudo_normal(adj, fn, q)) > 0;
        EXPECT_EQ(pseudo_outside, !inside) << "point " << p.x << " " << p.y << " " << p.z;
        if (feature_of(q) != FeatureKind::Face) {
            ++on_features;
            face_normal_wrong += (dot(d, fn[q.face]) > 0) == inside;
        }
    }
    // The set exercises the rule: many pairs on edges and vertices, some of which the
    // returned face's normal gets wrong.
    EXPECT_GT(on_features, 1000u);
    EXPECT_GT(face_normal_wrong, 0u);
}

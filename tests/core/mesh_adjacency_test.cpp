// SPDX-License-Identifier: MIT
#include "meshdiff/mesh_adjacency.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;

namespace {

// A grid with the hard cases added: a fin (a third face on an interior edge), a collapsed face
// (u, u, v) on an interior edge, two fans meeting at one vertex (a bow tie), a face repeating
// all three corners, and an unreferenced vertex.
TriangleMesh hard_mesh()
{
    TriangleMesh m = shapes::plane_grid(4, 4);
    const auto v = [&](Vec3 p) {
        m.positions.push_back(p);
        return static_cast<std::uint32_t>(m.positions.size() - 1);
    };
    const Face e = m.faces[5];                          // an interior face
    m.faces.push_back({e[0], e[1], v({0.3, 0.3, 1})});  // fin on edge e0-e1
    m.faces.push_back({e[1], e[1], e[2]});              // collapsed on edge e1-e2
    const std::uint32_t apex = v({3, 3, 0});
    m.faces.push_back({apex, v({4, 3, 0}), v({4, 4, 0})});
    m.faces.push_back({apex, v({2, 4, 1}), v({2, 5, 1})});  // second fan at apex
    const std::uint32_t lone = v({9, 9, 9});
    m.faces.push_back({lone, lone, lone});
    v({-5, -5, -5});  // unreferenced
    return m;
}

// Random triangles over few vertices: many non-manifold and repeated edges.
TriangleMesh random_soup(unsigned seed)
{
    std::mt19937 rng(seed);
    TriangleMesh m;
    std::uniform_real_distribution<double> x(-1, 1);
    for (int i = 0; i < 30; ++i) {
        m.positions.push_back({x(rng), x(rng), x(rng)});
    }
    std::uniform_int_distribution<std::uint32_t> pick(0, 29);
    for (int i = 0; i < 80; ++i) {
        m.faces.push_back({pick(rng), pick(rng), pick(rng)});
    }
    return m;
}

bool collapsed(const Face& t)
{
    return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// The documented definitions, brute force: every face per vertex; across from all faces that
// hold both ends; marks from the edges of non-collapsed faces and their fans around a vertex.
void expect_matches_brute_force(const TriangleMesh& m, int threads)
{
    const MeshAdjacency adj(m, threads);
    const std::size_t nv = m.n_vertices(), nf = m.n_faces();
    for (std::size_t v = 0; v < nv; ++v) {
        std::vector<std::uint32_t> want;
        for (std::uint32_t f = 0; f < nf; ++f) {
            for (std::uint32_t c : m.faces[f]) {
                if (c == v) {
                    want.push_back(f);
                }
            }
        }
        const auto got = adj.faces_of(v);
        EXPECT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), want) << "vertex " << v;
    }
    const FaceSides across(adj, threads);
    ASSERT_EQ(across.size(), nf);
    for (std::uint32_t f = 0; f < nf; ++f) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = m.faces[f][k], w = m.faces[f][(k + 1) % 3];
            std::set<std::uint32_t> others;
            for (std::uint32_t g = 0; g < nf; ++g) {
                const Face& o = m.faces[g];
                const bool has_u = o[0] == u || o[1] == u || o[2] == u;
                const bool has_w = o[0] == w || o[1] == w || o[2] == w;
                if (g != f && has_u && has_w) {
                    others.insert(g);
                }
            }
            const std::uint32_t want = u == w || others.size() > 1 ? FaceSides::many
                                       : others.empty()            ? no_face
                                                                   : *others.begin();
            EXPECT_EQ(across[f][k], want) << "face " << f << " side " << k;
        }
    }
    // Edges of non-collapsed faces -> their faces.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edges;
    for (std::uint32_t f = 0; f < nf; ++f) {
        const Face& t = m.faces[f];
        if (collapsed(t)) {
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            edges[std::minmax(t[k], t[(k + 1) % 3])].push_back(f);
        }
    }
    const auto marks = adj.vertex_marks();
    ASSERT_EQ(marks.size(), nv);
    for (std::uint32_t v = 0; v < nv; ++v) {
        bool boundary = false, non_manifold = false;
        std::vector<std::uint32_t> faces;
        for (std::uint32_t f = 0; f < nf; ++f) {
            const Face& t = m.faces[f];
            if (!collapsed(t) && (t[0] == v || t[1] == v || t[2] == v)) {
                faces.push_back(f);
            }
        }
        std::vector<std::size_t> parent(faces.size());
        std::iota(parent.begin(), parent.end(), 0);
        const auto root = [&](std::size_t i) {
            while (parent[i] != i) {
                i = parent[i];
            }
            return i;
        };
        for (const auto& [edge, on] : edges) {
            if (edge.first != v && edge.second != v) {
                continue;
            }
            boundary |= on.size() == 1;
            non_manifold |= on.size() > 2;
            for (std::uint32_t g : on) {
                const auto a = std::find(faces.begin(), faces.end(), on[0]) - faces.begin();
                const auto b = std::find(faces.begin(), faces.end(), g) - faces.begin();
                parent[root(b)] = root(a);
            }
        }
        std::size_t fans = 0;
        for (std::size_t i = 0; i < faces.size(); ++i) {
            fans += root(i) == i;
        }
        non_manifold |= fans > 1;
        const std::uint8_t want = (boundary ? 1 : 0) | (non_manifold ? 2 : 0);
        EXPECT_EQ(marks[v], want) << "vertex " << v;
    }
}

}  // namespace

TEST(MeshAdjacency, ClosedSphereHasTwoFacesOnEveryEdgeAndNoMarks)
{
    const TriangleMesh s = shapes::icosphere(1.0, 2);
    const MeshAdjacency adj(s, 2);
    const FaceSides all(adj, 2);
    for (std::size_t f = 0; f < all.size(); ++f) {
        const auto& sides = all[f];
        for (std::uint32_t g : sides) {
            EXPECT_NE(g, no_face);
            EXPECT_NE(g, FaceSides::many);
        }
    }
    for (std::uint8_t m : adj.vertex_marks()) {
        EXPECT_EQ(m, 0);
    }
    // Euler: an icosphere vertex has 5 or 6 faces, and the stars hold every corner once.
    std::size_t corners = 0;
    for (std::size_t v = 0; v < s.n_vertices(); ++v) {
        corners += adj.faces_of(v).size();
        EXPECT_GE(adj.faces_of(v).size(), 5u);
        EXPECT_LE(adj.faces_of(v).size(), 6u);
    }
    EXPECT_EQ(corners, 3 * s.n_faces());
}

TEST(MeshAdjacency, GridBoundaryVerticesAreMarked)
{
    const TriangleMesh g = shapes::plane_grid(5, 5);
    const MeshAdjacency adj(g);
    const Aabb box = bounding_box(g);
    for (std::size_t v = 0; v < g.n_vertices(); ++v) {
        const Vec3& p = g.positions[v];
        const bool rim =
            p.x == box.min.x || p.x == box.max.x || p.y == box.min.y || p.y == box.max.y;
        EXPECT_EQ(adj.vertex_marks()[v], rim ? 1 : 0) << v;
    }
}

TEST(MeshAdjacency, HardCasesMatchBruteForceAtAnyThreadCount)
{
    for (int threads : {1, 2, 3}) {
        expect_matches_brute_force(hard_mesh(), threads);
    }
}

TEST(MeshAdjacency, RandomSoupsMatchBruteForce)
{
    for (unsigned seed = 1; seed <= 20; ++seed) {
        expect_matches_brute_force(random_soup(seed), 2);
    }
}

TEST(MeshAdjacency, IndexOutOfRangeIsRefused)
{
    TriangleMesh m = shapes::plane_grid(2, 2);
    m.faces.push_back({0, 1, static_cast<std::uint32_t>(m.n_vertices())});
    EXPECT_THROW(MeshAdjacency(m, 1), InvalidInputError);
}

TEST(MeshAdjacency, SharedThroughTheComparisonOncePerMeshAndReleased)
{
    const TriangleMesh a = shapes::icosphere(1.0, 2), b = shapes::icosphere(1.0, 1);
    const Comparison cmp(a, b, 0, 2);
    const auto first = shared_adjacency(cmp, a);
    EXPECT_EQ(&first->mesh(), &a);
    EXPECT_EQ(shared_adjacency(cmp.reversed(), a).get(), first.get());
    EXPECT_NE(shared_adjacency(cmp, b).get(), first.get());
    cmp.release(adjacency_cache_key());
    EXPECT_NE(shared_adjacency(cmp, a).get(), first.get());
}

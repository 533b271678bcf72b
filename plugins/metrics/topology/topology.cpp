// SPDX-License-Identifier: MIT
#include "topology.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace meshdiff::topology {

namespace {

struct UnionFind
{
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t x)
    {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

bool degenerate(const TriangleMesh& m, const Face& f)
{
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
        return true;
    }
    const Vec3 &a = m.positions[f[0]], &b = m.positions[f[1]], &c = m.positions[f[2]];
    const double longest2 =
        std::max({squared_norm(b - a), squared_norm(c - b), squared_norm(a - c)});
    // Zero area up to rounding: |ab x ac| below 1e-12 of the longest edge squared.
    return norm(cross(b - a, c - a)) <= 1e-12 * longest2;
}

}  // namespace

TopologyCounts count_topology(const TriangleMesh& m)
{
    TopologyCounts t;
    t.vertices = m.n_vertices();
    t.faces = m.n_faces();
    const auto nv = static_cast<std::uint32_t>(m.n_vertices());

    // Half-edges (min, max, face, forward?) sorted by undirected edge.
    struct Half
    {
        std::uint32_t a, b, face;
        bool forward;
    };
    // Sorted by (a, b, face) with a counting sort on a (the half-edges are made in face order,
    // so each bucket is already in face order) and an insertion sort by b inside each bucket
    // (a vertex has a handful of edges): O(F) where std::sort took a fifth of a full compare.
    std::vector<char> referenced(nv, 0);
    std::vector<std::uint32_t> start(static_cast<std::size_t>(nv) + 1, 0);
    for (std::uint32_t f = 0; f < m.n_faces(); ++f) {
        const Face& tri = m.faces[f];
        t.degenerate_faces += degenerate(m, tri);
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t u = tri[i], v = tri[(i + 1) % 3];
            referenced[u] = 1;
            if (u != v) {
                ++start[std::min(u, v) + 1];
            }
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) {
        start[v + 1] += start[v];
    }
    std::vector<Half> half(start[nv]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t f = 0; f < m.n_faces(); ++f) {
            const Face& tri = m.faces[f];
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t u = tri[i], v = tri[(i + 1) % 3];
                if (u != v) {
                    const std::uint32_t a = std::min(u, v);
                    half[fill[a]++] = {a, std::max(u, v), f, u < v};
                }
            }
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (start[v + 1] - start[v] > 32) {
            // A high-valence vertex (a fan's apex): no quadratic insertion sort there.
            std::stable_sort(half.begin() + start[v], half.begin() + start[v + 1],
                             [](const Half& x, const Half& y) { return x.b < y.b; });
            continue;
        }
        for (std::uint32_t i = start[v] + 1; i < start[v + 1]; ++i) {
            const Half h = half[i];
            std::uint32_t j = i;
            // Stable: equal b keeps face order.
            while (j > start[v] && half[j - 1].b > h.b) {
                half[j] = half[j - 1];
                --j;
            }
            half[j] = h;
        }
    }

    // Components join through shared vertices (a pinch vertex joins its fans), as SOURCES.md
    // counts them.
    UnionFind verts(nv);
    for (const Face& f : m.faces) {
        verts.unite(f[0], f[1]);
        verts.unite(f[1], f[2]);
    }
    // The genus is summed over pieces joined through edges, so two spheres touching at one
    // vertex are two pieces of genus 0, not one piece of genus -1.
    UnionFind pieces(m.n_faces());
    UnionFind boundary(nv);
    std::vector<char> on_boundary(nv, 0), on_nm_edge(nv, 0);
    std::vector<char> face_open(m.n_faces(), 0);  // touches a boundary or non-manifold edge
    // Per vertex: its incident face-corners, joined into fans through the edges around it.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> fan_links;  // (face, face) around an edge
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i;
        while (j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b) {
            ++j;
        }
        const std::size_t n = j - i;
        ++t.edges;
        for (std::size_t k = i + 1; k < j; ++k) {
            pieces.unite(half[i].face, half[k].face);
        }
        if (n == 1) {
            ++t.boundary_edges;
            boundary.unite(half[i].a, half[i].b);
            on_boundary[half[i].a] = on_boundary[half[i].b] = 1;
            face_open[half[i].face] = 1;
        } else if (n == 2) {
            t.inconsistent_edges += half[i].forward == half[i + 1].forward;
        } else {
            ++t.non_manifold_edges;
            on_nm_edge[half[i].a] = on_nm_edge[half[i].b] = 1;
            for (std::size_t k = i; k < j; ++k) {
                face_open[half[k].face] = 1;
            }
        }
        i = j;
    }
    std::size_t referenced_count = 0;
    for (std::uint32_t v = 0; v < nv; ++v) {
        referenced_count += referenced[v];
    }
    t.unreferenced_vertices = nv - referenced_count;
    t.euler_characteristic = static_cast<long>(referenced_count) - static_cast<long>(t.edges) +
                             static_cast<long>(t.faces);

    std::vector<char> is_root(nv, 0);
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (referenced[v] && verts.find(v) == v) {
            is_root[v] = 1;
            ++t.components;
        }
    }
    std::vector<char> loop_root(nv, 0);
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (on_boundary[v] && !loop_root[boundary.find(v)]) {
            loop_root[boundary.find(v)] = 1;
            ++t.boundary_loops;
        }
    }

    // Fans: around each vertex v, two incident faces are in one fan when they share an edge
    // (v, w). Count fans per vertex with a union-find over the face-corners of v.
    std::vector<std::uint32_t> corner_start(nv + 1, 0);
    for (const Face& f : m.faces) {
        for (std::uint32_t v : f) {
            ++corner_start[v + 1];
        }
    }
    std::partial_sum(corner_start.begin(), corner_start.end(), corner_start.begin());
    std::vector<std::uint32_t> corner_face(corner_start.back());
    {
        std::vector<std::uint32_t> fill(corner_start.begin(), corner_start.end() - 1);
        for (std::uint32_t f = 0; f < m.n_faces(); ++f) {
            for (std::uint32_t v : m.faces[f]) {
                corner_face[fill[v]++] = f;
            }
        }
    }
    UnionFind corners(corner_face.size());
    auto corner_of = [&](std::uint32_t v, std::uint32_t f) {
        const auto begin = corner_face.begin() + corner_start[v];
        const auto end = corner_face.begin() + corner_start[v + 1];
        return static_cast<std::uint32_t>(std::lower_bound(begin, end, f) - corner_face.begin());
    };
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i;
        while (j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b) {
            ++j;
        }
        for (std::size_t k = i + 1; k < j; ++k) {
            for (std::uint32_t v : {half[i].a, half[i].b}) {
                corners.unite(corner_of(v, half[i].face), corner_of(v, half[k].face));
            }
        }
        i = j;
    }
    std::vector<long> fans(nv, 0);
    for (std::uint32_t v = 0; v < nv; ++v) {
        for (std::uint32_t c = corner_start[v]; c < corner_start[v + 1]; ++c) {
            // Corners of v are contiguous, so a root that is itself a corner of v starts a fan.
            fans[v] += corners.find(c) == c;
        }
        if (fans[v] > 1 || on_nm_edge[v]) {
            ++t.non_manifold_vertices;
        }
    }

    // Genus of the closed components, with pinch vertices split into their fans.
    std::vector<long> comp_v(m.n_faces(), 0), comp_e(m.n_faces(), 0), comp_f(m.n_faces(), 0);
    std::vector<char> comp_open(m.n_faces(), 0);
    for (std::uint32_t f = 0; f < m.n_faces(); ++f) {
        const auto r = pieces.find(f);
        ++comp_f[r];
        comp_open[r] |= face_open[f];
    }
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i;
        while (j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b) {
            ++j;
        }
        ++comp_e[pieces.find(half[i].face)];
        i = j;
    }
    // Each fan of a vertex is one vertex of the piece its faces belong to.
    for (std::uint32_t c = 0; c < corner_face.size(); ++c) {
        if (corners.find(c) == c) {
            ++comp_v[pieces.find(corner_face[c])];
        }
    }
    for (std::uint32_t r = 0; r < m.n_faces(); ++r) {
        if (pieces.find(r) == r && !comp_open[r]) {
            ++t.closed_components;
            t.genus += (2 - (comp_v[r] - comp_e[r] + comp_f[r])) / 2;
        }
    }
    return t;
}

}  // namespace meshdiff::topology

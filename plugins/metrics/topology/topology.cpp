// SPDX-License-Identifier: MIT
#include "topology.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

namespace meshdiff::topology {

namespace {

// Union-find that links the larger root under the smaller one, so parent[x] <= x always and the
// root of a set is its smallest element. Unions may run on several threads at once (CAS on the
// root, relaxed path halving, which only ever moves a pointer to another ancestor): the sets and
// their roots do not depend on the order of the unions, hence not on the thread count.
class MinUnionFind
{
public:
    explicit MinUnionFind(std::size_t n) : parent_(n)
    {
        std::iota(parent_.begin(), parent_.end(), 0u);
    }
    std::uint32_t find(std::uint32_t x)
    {
        for (;;) {
            const std::uint32_t p = load(x);
            if (p == x) {
                return x;
            }
            const std::uint32_t g = load(p);
            if (g != p) {
                std::atomic_ref<std::uint32_t>(parent_[x]).store(g, std::memory_order_relaxed);
            }
            x = g;
        }
    }
    void unite(std::uint32_t a, std::uint32_t b)
    {
        for (;;) {
            a = find(a);
            b = find(b);
            if (a == b) {
                return;
            }
            if (a < b) {
                std::swap(a, b);
            }
            std::uint32_t expected = a;
            if (std::atomic_ref<std::uint32_t>(parent_[a])
                    .compare_exchange_weak(expected, b, std::memory_order_acq_rel,
                                           std::memory_order_relaxed)) {
                return;
            }
        }
    }
    //! Replaces every parent by a dense set number 0, 1, ... in order of the sets' smallest
    //! elements and returns the number of sets. \pre no union runs concurrently.
    std::uint32_t to_dense_ids()
    {
        std::uint32_t next = 0;
        for (std::uint32_t x = 0; x < parent_.size(); ++x) {
            const std::uint32_t p = parent_[x];
            // p < x was visited already and holds its set's number; full path compression is
            // not needed because every entry below x is a number by now.
            parent_[x] = p == x ? next++ : parent_[p];
        }
        return next;
    }
    std::uint32_t operator[](std::uint32_t x) const { return parent_[x]; }

private:
    std::uint32_t load(std::uint32_t x)
    {
        return std::atomic_ref<std::uint32_t>(parent_[x]).load(std::memory_order_relaxed);
    }
    std::vector<std::uint32_t> parent_;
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

// Marks an entry of the vertex -> face lists as the first corner of a fan of that vertex.
constexpr std::uint32_t fan_root_bit = 0x80000000u;
constexpr std::uint32_t face_mask = ~fan_root_bit;

void add(std::atomic<std::size_t>& total, std::size_t n)
{
    total.fetch_add(n, std::memory_order_relaxed);
}

}  // namespace

TopologyCounts count_topology(const TriangleMesh& m, int threads)
{
    TopologyCounts t;
    t.vertices = m.n_vertices();
    t.faces = m.n_faces();
    if (m.n_faces() > face_mask || m.n_vertices() >= std::numeric_limits<std::uint32_t>::max()) {
        throw InvalidInputError("topology: the mesh has too many faces (" +
                                std::to_string(m.n_faces()) + ") for 31-bit face indices");
    }
    const auto nv = static_cast<std::uint32_t>(m.n_vertices());
    const auto nf = static_cast<std::uint32_t>(m.n_faces());

    // Every count is taken per vertex from its star: the faces that use it, in face order (a
    // face that repeats the vertex is listed once per corner). `start` holds the counts, then
    // the ends while filling, then the beginnings: no second offset array.
    std::vector<std::uint32_t> start(static_cast<std::size_t>(nv) + 1, 0);
    for (const Face& f : m.faces) {
        for (std::uint32_t v : f) {
            ++start[v + 1];
        }
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    // Written in full below: no zero-fill of 3F entries.
    const std::unique_ptr<std::uint32_t[]> star(new std::uint32_t[start[nv]]);
    for (std::uint32_t f = 0; f < nf; ++f) {
        for (std::uint32_t v : m.faces[f]) {
            star[start[v]++] = f;
        }
    }
    std::copy_backward(start.begin(), start.end() - 1, start.end());
    start[0] = 0;

    std::atomic<std::size_t> degenerate_faces{0};
    parallel_for(
        nf, threads,
        [&](std::size_t begin, std::size_t end) {
            std::size_t n = 0;
            for (std::size_t f = begin; f < end; ++f) {
                n += degenerate(m, m.faces[f]);
            }
            add(degenerate_faces, n);
        },
        4096);

    // Pieces are faces joined through edges: the genus is summed over them, so two spheres
    // touching at one vertex are two pieces of genus 0, not one piece of genus -1.
    MinUnionFind pieces(nf);
    MinUnionFind boundary(nv);
    // Per half-edge 3f + i: whether it stands for its edge in the piece counts (the first
    // half-edge of the edge's smallest face); per face: whether it touches a boundary or
    // non-manifold edge. Each edge is written by its smaller end only, so no two threads write
    // one byte of counted (several may store 1 into one byte of face_open: relaxed atomics).
    std::vector<std::uint8_t> counted(3 * static_cast<std::size_t>(nf), 0);
    std::vector<std::uint8_t> face_open(nf, 0);
    std::vector<std::uint8_t> on_boundary(nv, 0);
    std::atomic<std::size_t> referenced{0}, edges{0}, boundary_edges{0}, inconsistent{0},
        nm_edges{0}, nm_vertices{0};

    // One pass over the vertices. The half-edges (u, w), u != w, of v's faces with v as one end,
    // grouped by their other end w, are the edges (v, w) with all their faces: v sees every
    // edge it is on, so its boundary and non-manifold state and its fans are local to it, and
    // the edge itself is counted once, by its smaller end.
    parallel_for(
        nv, threads,
        [&](std::size_t begin, std::size_t end) {
            std::vector<std::uint32_t> slot_face, slot_entry, fan;
            // (other end << 32) | (slot << 3) | (half-edge i << 1) | (u < w): sorts by other
            // end, then face order.
            std::vector<std::uint64_t> halves;
            std::size_t n_ref = 0, n_edges = 0, n_boundary = 0, n_inconsistent = 0, n_nm_edges = 0,
                        n_nm_vertices = 0;
            for (auto v = static_cast<std::uint32_t>(begin); v < end; ++v) {
                if (start[v] == start[v + 1]) {
                    continue;
                }
                ++n_ref;
                std::size_t fans = 0;
                // Slots: the distinct faces of v. A second or third corner of v in one face
                // shares no edge with another face through v: a fan of its own.
                slot_face.clear();
                slot_entry.clear();
                for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
                    if (!slot_face.empty() && slot_face.back() == star[i]) {
                        star[i] |= fan_root_bit;
                        ++fans;
                        continue;
                    }
                    slot_face.push_back(star[i]);
                    slot_entry.push_back(i);
                }
                if (slot_face.size() > 0x1fffffffu) {
                    throw InvalidInputError("topology: vertex " + std::to_string(v) + " has " +
                                            std::to_string(slot_face.size()) +
                                            " faces, more than 2^29");
                }
                halves.clear();
                for (std::uint32_t s = 0; s < slot_face.size(); ++s) {
                    const Face& tri = m.faces[slot_face[s]];
                    for (int i = 0; i < 3; ++i) {
                        const std::uint32_t u = tri[i], w = tri[(i + 1) % 3];
                        if (u == w || (u != v && w != v)) {
                            continue;
                        }
                        halves.push_back(static_cast<std::uint64_t>(u == v ? w : u) << 32 |
                                         std::uint64_t{s} << 3 | std::uint64_t(i) << 1 |
                                         (u < w ? 1u : 0u));
                    }
                }
                if (halves.size() > 48) {
                    // A high-valence vertex (a fan's apex): no quadratic insertion sort there.
                    std::sort(halves.begin(), halves.end());
                } else {
                    for (std::size_t i = 1; i < halves.size(); ++i) {
                        const std::uint64_t h = halves[i];
                        std::size_t j = i;
                        while (j > 0 && halves[j - 1] > h) {
                            halves[j] = halves[j - 1];
                            --j;
                        }
                        halves[j] = h;
                    }
                }
                fan.resize(slot_face.size());
                std::iota(fan.begin(), fan.end(), 0u);
                auto fan_root = [&](std::uint32_t s) {
                    while (fan[s] != s) {
                        s = fan[s] = fan[fan[s]];
                    }
                    return s;
                };
                bool nm_edge = false, boundary_end = false;
                for (std::size_t i = 0; i < halves.size();) {
                    const auto w = static_cast<std::uint32_t>(halves[i] >> 32);
                    std::size_t j = i + 1;
                    while (j < halves.size() && static_cast<std::uint32_t>(halves[j] >> 32) == w) {
                        ++j;
                    }
                    const std::size_t n = j - i;
                    auto slot = [&](std::size_t k) {
                        return static_cast<std::uint32_t>(halves[k] >> 3) & 0x1fffffffu;
                    };
                    for (std::size_t k = i + 1; k < j; ++k) {
                        fan[fan_root(slot(k))] = fan_root(slot(i));
                    }
                    boundary_end |= n == 1;
                    nm_edge |= n > 2;
                    if (w > v) {
                        ++n_edges;
                        const std::uint32_t f0 = slot_face[slot(i)];
                        counted[3 * std::size_t{f0} + ((halves[i] >> 1) & 3)] = 1;
                        for (std::size_t k = i + 1; k < j; ++k) {
                            pieces.unite(f0, slot_face[slot(k)]);
                        }
                        if (n == 1) {
                            ++n_boundary;
                            boundary.unite(v, w);
                        } else if (n == 2) {
                            n_inconsistent += (halves[i] & 1) == (halves[i + 1] & 1);
                        } else {
                            ++n_nm_edges;
                        }
                        if (n != 2) {
                            for (std::size_t k = i; k < j; ++k) {
                                std::atomic_ref<std::uint8_t>(face_open[slot_face[slot(k)]])
                                    .store(1, std::memory_order_relaxed);
                            }
                        }
                    }
                    i = j;
                }
                for (std::uint32_t s = 0; s < slot_face.size(); ++s) {
                    if (fan[s] == s) {
                        star[slot_entry[s]] |= fan_root_bit;
                        ++fans;
                    }
                }
                on_boundary[v] = boundary_end;
                n_nm_vertices += fans > 1 || nm_edge;
            }
            add(referenced, n_ref);
            add(edges, n_edges);
            add(boundary_edges, n_boundary);
            add(inconsistent, n_inconsistent);
            add(nm_edges, n_nm_edges);
            add(nm_vertices, n_nm_vertices);
        },
        1024);

    t.degenerate_faces = degenerate_faces;
    t.edges = edges;
    t.boundary_edges = boundary_edges;
    t.inconsistent_edges = inconsistent;
    t.non_manifold_edges = nm_edges;
    t.non_manifold_vertices = nm_vertices;
    t.unreferenced_vertices = nv - referenced;
    t.euler_characteristic = static_cast<long>(referenced.load()) - static_cast<long>(t.edges) +
                             static_cast<long>(t.faces);
    for (std::uint32_t v = 0; v < nv; ++v) {
        t.boundary_loops += on_boundary[v] && boundary.find(v) == v;
    }

    // Per piece: V (its fans: a pinch vertex is split), E and F, and whether it is open.
    const std::uint32_t n_pieces = pieces.to_dense_ids();
    std::vector<long> piece_v(n_pieces, 0), piece_e(n_pieces, 0), piece_f(n_pieces, 0);
    std::vector<std::uint8_t> piece_open(n_pieces, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const std::uint32_t p = pieces[f];
        ++piece_f[p];
        piece_e[p] += counted[3 * std::size_t{f}] + counted[3 * std::size_t{f} + 1] +
                      counted[3 * std::size_t{f} + 2];
        piece_open[p] |= face_open[f];
    }
    // Components join pieces through shared vertices (a pinch vertex joins its fans), as
    // SOURCES.md counts them.
    MinUnionFind components(n_pieces);
    for (std::uint32_t v = 0; v < nv; ++v) {
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
            const std::uint32_t p = pieces[star[i] & face_mask];
            piece_v[p] += (star[i] & fan_root_bit) != 0;
            components.unite(p, pieces[star[start[v]] & face_mask]);
        }
    }
    for (std::uint32_t p = 0; p < n_pieces; ++p) {
        t.components += components.find(p) == p;
        if (!piece_open[p]) {
            ++t.closed_components;
            t.genus += (2 - (piece_v[p] - piece_e[p] + piece_f[p])) / 2;
        }
    }
    return t;
}

}  // namespace meshdiff::topology

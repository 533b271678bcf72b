// SPDX-License-Identifier: MIT
#include "mesh_neighbourhood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "meshdiff/errors.h"

namespace meshdiff::curvature {

namespace {

constexpr std::uint8_t referenced_bit = 1;
constexpr std::uint8_t good_face_bit = 2;

// Union-find over the face corners 3f + k, with path halving: near-linear overall.
class CornerSets
{
public:
    explicit CornerSets(std::size_t n) : parent_(n)
    {
        std::iota(parent_.begin(), parent_.end(), 0u);
    }
    std::uint32_t find(std::uint32_t x)
    {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

private:
    std::vector<std::uint32_t> parent_;
};

// The corner of face f at vertex v. \pre f uses v and has no repeated index.
std::uint32_t corner(const TriangleMesh& mesh, std::uint32_t f, std::uint32_t v)
{
    const Face& t = mesh.faces[f];
    return 3 * f + (t[0] == v ? 0u : (t[1] == v ? 1u : 2u));
}

}  // namespace

CurvatureFlags CurvatureFlags::from_bits(std::vector<std::uint8_t> bits)
{
    CurvatureFlags out;
    for (std::uint8_t b : bits) {
        out.boundary += has(b, VertexFlag::Boundary);
        out.non_manifold += has(b, VertexFlag::NonManifold);
        out.degenerate += has(b, VertexFlag::Degenerate);
        out.unreferenced += has(b, VertexFlag::Unreferenced);
        out.no_two_face_edge += has(b, VertexFlag::NoTwoFaceEdge);
    }
    out.bits = std::move(bits);
    return out;
}

std::array<double, 3> corner_angles(const Vec3& a, const Vec3& b, const Vec3& c)
{
    // |u × w| is twice the triangle's area at every corner: compute it once.
    const double twice_area = norm(cross(b - a, c - a));
    return {std::atan2(twice_area, dot(b - a, c - a)), std::atan2(twice_area, dot(c - b, a - b)),
            std::atan2(twice_area, dot(a - c, b - c))};
}

bool is_degenerate_face(const TriangleMesh& mesh, const Face& face)
{
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) {
        return true;
    }
    const Vec3& a = mesh.positions[face[0]];
    const Vec3& b = mesh.positions[face[1]];
    const Vec3& c = mesh.positions[face[2]];
    const double longest2 =
        std::max({squared_norm(b - a), squared_norm(c - b), squared_norm(a - c)});
    const double twice_area = norm(cross(b - a, c - a));
    // note: the relative test is the one metric.topology uses, so both count the same faces.
    return twice_area <= 1e-12 * longest2 || twice_area < 1e-300;
}

MeshNeighbourhood::MeshNeighbourhood(const TriangleMesh& mesh) : mesh_(&mesh)
{
    check_mesh(mesh, "curvature", false);
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
    // Corners are numbered 3f + k in 32 bits; vertex indices are 32-bit already.
    if (nf >= std::numeric_limits<std::uint32_t>::max() / 3 ||
        nv >= std::numeric_limits<std::uint32_t>::max()) {
        throw InvalidInputError("curvature: the mesh has too many faces (" + std::to_string(nf) +
                                ") for 32-bit corner indices");
    }
    flags_.assign(nv, 0);
    area_.assign(nv, 0.0);
    face_degenerate_.assign(nf, 0);

    // Pass 1: degeneracy, areas, and the half-edge count of every bucket. A half-edge (a, b)
    // is filed under its smaller end, so one bucket sort groups the faces of each edge.
    std::vector<std::uint8_t> state(nv, 0);
    std::vector<std::uint32_t> start(nv + 1, 0);
    for (std::size_t f = 0; f < nf; ++f) {
        const Face& t = mesh.faces[f];
        for (std::uint32_t v : t) {
            state[v] |= referenced_bit;
        }
        const bool collapsed = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
        if (collapsed) {
            face_degenerate_[f] = collapsed_;
            continue;
        }
        if (is_degenerate_face(mesh, t)) {
            face_degenerate_[f] = 1;
        } else {
            const Vec3& a = mesh.positions[t[0]];
            const double area =
                0.5 * norm(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
            for (std::uint32_t v : t) {
                area_[v] += area;
                state[v] |= good_face_bit;
            }
        }
        for (int k = 0; k < 3; ++k) {
            ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
        }
    }
    std::partial_sum(start.begin(), start.end(), start.begin());

    // Pass 2: fill the buckets with (larger end << 32 | face).
    std::vector<std::uint64_t> half(start[nv]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t f = 0; f < nf; ++f) {
            if (face_degenerate_[f] == collapsed_) {
                continue;
            }
            const Face& t = mesh.faces[f];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = t[k], b = t[(k + 1) % 3];
                half[fill[std::min(a, b)]++] = (static_cast<std::uint64_t>(std::max(a, b)) << 32) |
                                               static_cast<std::uint32_t>(f);
            }
        }
    }

    // Pass 3: per bucket, sort (buckets are as small as the vertex degree), then walk the runs
    // of equal edges: classify their ends and join the corners of their faces into fans.
    CornerSets fans(3 * nf);
    two_face_edges_.reserve(half.size() / 2);
    for (std::uint32_t a = 0; a < nv; ++a) {
        const auto first = half.begin() + start[a];
        const auto last = half.begin() + start[a + 1];
        std::sort(first, last);
        for (auto i = first; i != last;) {
            const auto b = static_cast<std::uint32_t>(*i >> 32);
            auto j = i;
            while (j != last && static_cast<std::uint32_t>(*j >> 32) == b) {
                ++j;
            }
            const auto f0 = static_cast<std::uint32_t>(*i);
            const auto n = j - i;
            if (n == 1) {
                flags_[a] |= bit(VertexFlag::Boundary);
                flags_[b] |= bit(VertexFlag::Boundary);
            } else {
                if (n == 2) {
                    two_face_edges_.push_back({{a, b}, {f0, static_cast<std::uint32_t>(*(i + 1))}});
                } else {
                    flags_[a] |= bit(VertexFlag::NonManifold);
                    flags_[b] |= bit(VertexFlag::NonManifold);
                }
                for (auto k = i + 1; k != j; ++k) {
                    const auto f = static_cast<std::uint32_t>(*k);
                    fans.unite(corner(mesh, f, a), corner(mesh, f0, a));
                    fans.unite(corner(mesh, f, b), corner(mesh, f0, b));
                }
            }
            i = j;
        }
    }

    // Fans: every set of corners of one vertex has exactly one root, so a vertex with two
    // root corners has two fans (a pinch: non-manifold).
    std::vector<std::uint8_t> roots(nv, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (face_degenerate_[f] == collapsed_) {
            continue;
        }
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.faces[f][k];
            if (fans.find(3 * f + k) == 3 * f + k && roots[v] < 2) {
                ++roots[v];
            }
        }
    }
    for (std::size_t v = 0; v < nv; ++v) {
        if (!(state[v] & referenced_bit)) {
            flags_[v] = bit(VertexFlag::Unreferenced);
            continue;
        }
        if (roots[v] > 1) {
            flags_[v] |= bit(VertexFlag::NonManifold);
        }
        if (!(state[v] & good_face_bit)) {
            flags_[v] |= bit(VertexFlag::Degenerate);
            area_[v] = 0;
        }
    }
}

}  // namespace meshdiff::curvature

// SPDX-License-Identifier: MIT
#include "meshdiff/mesh_adjacency.h"

#include <limits>
#include <numeric>

#include "meshdiff/comparison.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

namespace meshdiff {

namespace {

// The key names the type and its layout version.
const std::string cache_key = "meshdiff::MeshAdjacency/1";

}  // namespace

MeshAdjacency::MeshAdjacency(const TriangleMesh& mesh, int threads)
    : mesh_(&mesh), threads_(threads)
{
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
    if (nf >= std::numeric_limits<std::uint32_t>::max() / 3 ||
        nv >= std::numeric_limits<std::uint32_t>::max()) {
        throw InvalidInputError("adjacency: the mesh has too many faces (" + std::to_string(nf) +
                                ") for 32-bit star offsets");
    }
    // The stars, by a counting sort in face order (serial: it is memory-bound, and the order
    // within a star must be the face order whatever the thread count).
    ring_offsets_.assign(nv + 1, 0);
    for (std::size_t f = 0; f < nf; ++f) {
        for (std::uint32_t v : mesh.faces[f]) {
            if (v >= nv) {
                throw InvalidInputError("adjacency: face " + std::to_string(f) + " uses vertex " +
                                        std::to_string(v) + " of " + std::to_string(nv));
            }
            ++ring_offsets_[v + 1];
        }
    }
    std::partial_sum(ring_offsets_.begin(), ring_offsets_.end(), ring_offsets_.begin());
    ring_faces_.resize(ring_offsets_.back());
    {
        std::vector<std::uint32_t> fill(ring_offsets_.begin(), ring_offsets_.end() - 1);
        for (std::size_t f = 0; f < nf; ++f) {
            for (std::uint32_t v : mesh.faces[f]) {
                ring_faces_[fill[v]++] = static_cast<std::uint32_t>(f);
            }
        }
    }
}

FaceSides::FaceSides(const MeshAdjacency& adjacency, int threads)
{
    // The faces on each edge, from the star of its first end.
    {
        const TriangleMesh& mesh = adjacency.mesh();
        const std::size_t nf = mesh.n_faces();
        sides_.resize(nf);
        parallel_for(nf, threads, [&](std::size_t b, std::size_t e) {
            for (std::size_t f = b; f < e; ++f) {
                const Face& t = mesh.faces[f];
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t u = t[k], v = t[(k + 1) % 3];
                    std::uint32_t found = u == v ? many : no_face;
                    const auto ring = adjacency.faces_of(u);
                    for (std::size_t i = 0; i < ring.size() && found != many; ++i) {
                        const std::uint32_t g = ring[i];
                        const Face& o = mesh.faces[g];
                        // A collapsed face is listed once per corner: look at it once.
                        if (g == f || (i > 0 && ring[i - 1] == g) ||
                            (o[0] != v && o[1] != v && o[2] != v)) {
                            continue;
                        }
                        found = found == no_face ? g : many;
                    }
                    sides_[f][k] = found;
                }
            }
        });
    }
}

std::span<const std::uint8_t> MeshAdjacency::vertex_marks() const
{
    std::call_once(marks_once_, [&] {
        const std::size_t nv = mesh_->n_vertices();
        const int threads = threads_;
        // Vertex marks, from the edges around each vertex: boundary and non-manifold edges, and
        // the fans (non-collapsed faces of v joined through the edges around v).
        marks_.resize(nv);
        parallel_for(
            nv, threads,
            [&](std::size_t begin, std::size_t end) {
                std::vector<std::uint64_t> scratch;
                std::vector<std::uint32_t> fan;
                for (auto v = static_cast<std::uint32_t>(begin); v < end; ++v) {
                    const auto faces = faces_of(v);
                    fan.resize(faces.size());
                    std::iota(fan.begin(), fan.end(), 0u);
                    auto root = [&](std::uint32_t s) {
                        while (fan[s] != s) {
                            s = fan[s] = fan[fan[s]];
                        }
                        return s;
                    };
                    auto slot = [&](std::uint64_t half) {
                        const auto f = static_cast<std::uint32_t>(half);
                        return static_cast<std::uint32_t>(
                            std::lower_bound(faces.begin(), faces.end(), f) - faces.begin());
                    };
                    std::uint8_t bits = 0;
                    for_each_edge_of(
                        *this, v, scratch,
                        [&](std::uint32_t, const std::uint64_t* halves, std::size_t n) {
                            if (n == 1) {
                                bits |= static_cast<std::uint8_t>(VertexMark::Boundary);
                            } else if (n > 2) {
                                bits |= static_cast<std::uint8_t>(VertexMark::NonManifold);
                            }
                            const std::uint32_t first = root(slot(halves[0]));
                            for (std::size_t k = 1; k < n; ++k) {
                                fan[root(slot(halves[k]))] = first;
                            }
                        });
                    std::size_t fans = 0;
                    for (std::uint32_t s = 0; s < faces.size(); ++s) {
                        fans += fan[s] == s && !face_collapsed(faces[s]);
                    }
                    if (fans > 1) {
                        bits |= static_cast<std::uint8_t>(VertexMark::NonManifold);
                    }
                    marks_[v] = bits;
                }
            },
            1024);
    });
    return marks_;
}

std::size_t MeshAdjacency::memory_bytes() const
{
    return ring_offsets_.capacity() * sizeof(std::uint32_t) +
           ring_faces_.capacity() * sizeof(std::uint32_t) + marks_.capacity();
}

const std::string& adjacency_cache_key()
{
    return cache_key;
}

std::shared_ptr<const MeshAdjacency> shared_adjacency(const Comparison& cmp,
                                                      const TriangleMesh& mesh)
{
    return cmp.cached<MeshAdjacency>(
        mesh, cache_key, [&] { return std::make_shared<MeshAdjacency>(mesh, cmp.threads()); });
}

}  // namespace meshdiff

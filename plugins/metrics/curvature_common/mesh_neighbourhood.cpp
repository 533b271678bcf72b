// SPDX-License-Identifier: MIT
#include "mesh_neighbourhood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

namespace meshdiff::curvature {

namespace {

// The key of the shared neighbourhood: it names the type and its layout version.
const std::string cache_key = "meshdiff::curvature::MeshNeighbourhood/2";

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

double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c, int k)
{
    // The expressions of corner_angles, one corner.
    const double twice_area = norm(cross(b - a, c - a));
    switch (k) {
        case 0:
            return std::atan2(twice_area, dot(b - a, c - a));
        case 1:
            return std::atan2(twice_area, dot(c - b, a - b));
        default:
            return std::atan2(twice_area, dot(a - c, b - c));
    }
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

MeshNeighbourhood::MeshNeighbourhood(const TriangleMesh& mesh, int threads) : mesh_(&mesh)
{
    check_mesh(mesh, "curvature", false);
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
    // Faces are packed with a 32-bit vertex in 64 bits; corner offsets are 32-bit.
    if (nf >= std::numeric_limits<std::uint32_t>::max() / 3 ||
        nv >= std::numeric_limits<std::uint32_t>::max()) {
        throw InvalidInputError("curvature: the mesh has too many faces (" + std::to_string(nf) +
                                ") for 32-bit corner indices");
    }
    // Pass 1, per face: degeneracy.
    face_degenerate_.resize(nf);
    parallel_for(
        nf, threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t f = begin; f < end; ++f) {
                const Face& t = mesh.faces[f];
                const bool collapsed = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
                face_degenerate_[f] = collapsed ? collapsed_ : is_degenerate_face(mesh, t) ? 1 : 0;
            }
        },
        4096);

    // Pass 2: the stars, by a counting sort in face order. `start_` holds the counts, then the
    // ends while filling, then the beginnings.
    start_.assign(nv + 1, 0);
    for (const Face& t : mesh.faces) {
        for (std::uint32_t v : t) {
            ++start_[v + 1];
        }
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    star_.reset(new std::uint32_t[start_[nv]]);  // written in full: no zero-fill
    for (std::uint32_t f = 0; f < nf; ++f) {
        for (std::uint32_t v : mesh.faces[f]) {
            star_[start_[v]++] = f;
        }
    }
    std::copy_backward(start_.begin(), start_.end() - 1, start_.end());
    start_[0] = 0;

    // Pass 3, per vertex: the incident area (summed in face order, as a face-by-face pass
    // would) and the classification from the edges around the vertex.
    flags_.resize(nv);
    area_.resize(nv);
    parallel_for(
        nv, threads,
        [&](std::size_t begin, std::size_t end) {
            std::vector<std::uint64_t> scratch;
            std::vector<std::uint32_t> fan;
            for (auto v = static_cast<std::uint32_t>(begin); v < end; ++v) {
                const auto faces = faces_of(v);
                if (faces.empty()) {
                    flags_[v] = bit(VertexFlag::Unreferenced);
                    area_[v] = 0;
                    continue;
                }
                double area = 0;
                bool good = false;
                for (std::uint32_t f : faces) {
                    if (face_degenerate_[f] == 0) {
                        const Face& t = mesh.faces[f];
                        const Vec3& a = mesh.positions[t[0]];
                        area +=
                            0.5 * norm(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
                        good = true;
                    }
                }
                // Fans: the non-collapsed faces of v (by position in its star) joined through
                // the edges around v.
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
                for_each_edge_of(*this, v, scratch,
                                 [&](std::uint32_t, const std::uint64_t* halves, std::size_t n) {
                                     if (n == 1) {
                                         bits |= bit(VertexFlag::Boundary);
                                     } else if (n > 2) {
                                         bits |= bit(VertexFlag::NonManifold);
                                     }
                                     const std::uint32_t first = root(slot(halves[0]));
                                     for (std::size_t k = 1; k < n; ++k) {
                                         fan[root(slot(halves[k]))] = first;
                                     }
                                 });
                std::size_t fans = 0;
                for (std::uint32_t s = 0; s < faces.size(); ++s) {
                    fans += fan[s] == s && face_degenerate_[faces[s]] != collapsed_;
                }
                if (fans > 1) {
                    bits |= bit(VertexFlag::NonManifold);
                }
                if (!good) {
                    bits |= bit(VertexFlag::Degenerate);
                    area = 0;
                }
                flags_[v] = bits;
                area_[v] = area;
            }
        },
        1024);
}

const std::string& neighbourhood_cache_key()
{
    return cache_key;
}

std::shared_ptr<const MeshNeighbourhood> shared_neighbourhood(const Comparison& cmp,
                                                              const TriangleMesh& mesh)
{
    return cmp.cached<MeshNeighbourhood>(
        mesh, cache_key, [&] { return std::make_shared<MeshNeighbourhood>(mesh, cmp.threads()); });
}

}  // namespace meshdiff::curvature

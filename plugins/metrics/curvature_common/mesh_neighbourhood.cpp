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
const std::string cache_key = "meshdiff::curvature::MeshNeighbourhood/3";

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
        out.degenerate_neighbour += has(b, VertexFlag::DegenerateNeighbour);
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

// Core's marks are the curvature flags of the same name (DESIGN §3 defines both once).
static_assert(static_cast<std::uint8_t>(VertexMark::Boundary) == bit(VertexFlag::Boundary) &&
              static_cast<std::uint8_t>(VertexMark::NonManifold) == bit(VertexFlag::NonManifold));

namespace {

// check_mesh before the adjacency reads any index.
std::shared_ptr<const MeshAdjacency> checked_adjacency(const TriangleMesh& mesh, int threads)
{
    check_mesh(mesh, "curvature", false);
    return std::make_shared<const MeshAdjacency>(mesh, threads);
}

}  // namespace

MeshNeighbourhood::MeshNeighbourhood(const TriangleMesh& mesh, int threads)
    : MeshNeighbourhood(checked_adjacency(mesh, threads), threads)
{
}

MeshNeighbourhood::MeshNeighbourhood(std::shared_ptr<const MeshAdjacency> adjacency, int threads)
    : adjacency_(std::move(adjacency))
{
    const TriangleMesh& mesh = adjacency_->mesh();
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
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

    // Pass 2, per vertex: the incident area (summed in face order, as a face-by-face pass
    // would), the boundary and non-manifold marks of the adjacency, and the degenerate and
    // unreferenced vertices.
    const std::span<const std::uint8_t> marks = adjacency_->vertex_marks();
    flags_.resize(nv);
    area_.resize(nv);
    parallel_for(
        nv, threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t v = begin; v < end; ++v) {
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
                std::uint8_t bits = marks[v];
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
    return cmp.cached<MeshNeighbourhood>(mesh, cache_key, [&] {
        check_mesh(mesh, "curvature", false);
        return std::make_shared<MeshNeighbourhood>(shared_adjacency(cmp, mesh), cmp.threads());
    });
}

}  // namespace meshdiff::curvature

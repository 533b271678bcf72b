// SPDX-License-Identifier: MIT
#include "edge_curvature.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/parallel.h"

namespace meshdiff::curvature {

namespace {

// The pass of both public forms: `normal(f, slot)` gives the unit normal of face f, the
// slot-th face of faces_of(v), through `prepare(v)` called first for every vertex.
template <class Prepare, class Normal>
std::vector<double> edge_pass(const MeshNeighbourhood& nb, double eta, CurvatureFlags& flags,
                              int threads, Prepare&& prepare, Normal&& normal)
{
    if (!(eta > 0) || !std::isfinite(eta)) {
        throw InvalidInputError("edge curvature: eta must be a positive number, not " +
                                std::to_string(eta));
    }
    std::vector<double> out(nb.mesh().n_vertices());
    std::vector<std::uint8_t> bits = nb.vertex_flags();
    parallel_for(
        out.size(), threads,
        [&](std::size_t begin, std::size_t end) {
            std::vector<std::uint64_t> scratch;
            std::vector<Vec3> local;
            for (auto v = static_cast<std::uint32_t>(begin); v < end; ++v) {
                if (bits[v] & undefined_bits) {
                    out[v] = std::numeric_limits<double>::quiet_NaN();
                    continue;
                }
                prepare(v, local);
                const auto faces = nb.faces_of(v);
                auto slot = [&](std::uint32_t f) {
                    return static_cast<std::size_t>(
                        std::lower_bound(faces.begin(), faces.end(), f) - faces.begin());
                };
                // The edges of v in increasing order of their other end: the order in which a
                // pass over all edges sorted by (smaller end, larger end) adds them at v.
                double sum = 0;
                std::uint32_t m = 0;
                for_each_edge_of(
                    nb, v, scratch, [&](std::uint32_t, const std::uint64_t* halves, std::size_t n) {
                        if (n != 2) {
                            return;
                        }
                        const auto f0 = static_cast<std::uint32_t>(halves[0]);
                        const auto f1 = static_cast<std::uint32_t>(halves[1]);
                        if (nb.face_degenerate(f0) || nb.face_degenerate(f1)) {
                            return;
                        }
                        const Vec3& n1 = normal(f0, slot(f0), local);
                        const Vec3& n2 = normal(f1, slot(f1), local);
                        const double bend = std::atan2(norm(cross(n1, n2)), dot(n1, n2));
                        sum += 1 / (std::numbers::pi - bend + eta);
                        ++m;
                    });
                if (m == 0) {
                    bits[v] |= bit(VertexFlag::NoTwoFaceEdge);
                    out[v] = std::numeric_limits<double>::quiet_NaN();
                } else {
                    out[v] = sum / m;
                }
            }
        },
        1024);
    flags = CurvatureFlags::from_bits(std::move(bits));
    return out;
}

}  // namespace

std::vector<double> edge_curvature(const MeshNeighbourhood& nb, double eta,
                                   const std::vector<Vec3>& normals, CurvatureFlags& flags,
                                   int threads)
{
    if (normals.size() != nb.mesh().n_faces()) {
        throw InvalidInputError("edge curvature: " + std::to_string(normals.size()) +
                                " face normals for " + std::to_string(nb.mesh().n_faces()) +
                                " faces");
    }
    return edge_pass(
        nb, eta, flags, threads, [](std::uint32_t, std::vector<Vec3>&) {},
        [&](std::uint32_t f, std::size_t, const std::vector<Vec3>&) -> const Vec3& {
            return normals[f];
        });
}

std::vector<double> edge_curvature(const MeshNeighbourhood& nb, double eta, CurvatureFlags& flags,
                                   int threads)
{
    const TriangleMesh& mesh = nb.mesh();
    return edge_pass(
        nb, eta, flags, threads,
        [&](std::uint32_t v, std::vector<Vec3>& local) {
            // The normals of v's faces, by the expression of meshdiff::face_normals (the same
            // bits): no array of F normals.
            local.clear();
            for (std::uint32_t f : nb.faces_of(v)) {
                const Face& t = mesh.faces[f];
                const Vec3& a = mesh.positions[t[0]];
                local.push_back(
                    normalized(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a)));
            }
        },
        [](std::uint32_t, std::size_t slot, const std::vector<Vec3>& local) -> const Vec3& {
            return local[slot];
        });
}

std::vector<double> edge_curvature(const TriangleMesh& mesh, double eta, CurvatureFlags* flags,
                                   const std::vector<Vec3>* face_normals)
{
    const MeshNeighbourhood nb(mesh);
    CurvatureFlags local;
    CurvatureFlags& out = flags ? *flags : local;
    if (face_normals) {
        return edge_curvature(nb, eta, *face_normals, out);
    }
    return edge_curvature(nb, eta, meshdiff::face_normals(mesh), out);
}

}  // namespace meshdiff::curvature

// SPDX-License-Identifier: MIT
#include "edge_curvature.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::curvature {

std::vector<double> edge_curvature(const MeshNeighbourhood& nb, double eta,
                                   const std::vector<Vec3>& normals, CurvatureFlags& flags)
{
    const TriangleMesh& mesh = nb.mesh();
    if (!(eta > 0) || !std::isfinite(eta)) {
        throw InvalidInputError("edge curvature: eta must be a positive number, not " +
                                std::to_string(eta));
    }
    if (normals.size() != mesh.n_faces()) {
        throw InvalidInputError("edge curvature: " + std::to_string(normals.size()) +
                                " face normals for " + std::to_string(mesh.n_faces()) + " faces");
    }
    std::vector<double> sum(mesh.n_vertices(), 0.0);
    std::vector<std::uint32_t> m(mesh.n_vertices(), 0);
    for (const TwoFaceEdge& e : nb.two_face_edges()) {
        if (nb.face_degenerate(e.f[0]) || nb.face_degenerate(e.f[1])) {
            continue;
        }
        const Vec3& n1 = normals[e.f[0]];
        const Vec3& n2 = normals[e.f[1]];
        const double bend = std::atan2(norm(cross(n1, n2)), dot(n1, n2));
        const double w = 1 / (std::numbers::pi - bend + eta);
        for (std::uint32_t v : e.v) {
            sum[v] += w;
            ++m[v];
        }
    }
    std::vector<std::uint8_t> bits = nb.vertex_flags();
    for (std::size_t v = 0; v < sum.size(); ++v) {
        if (bits[v] & undefined_bits) {
            sum[v] = std::numeric_limits<double>::quiet_NaN();
        } else if (m[v] == 0) {
            bits[v] |= bit(VertexFlag::NoTwoFaceEdge);
            sum[v] = std::numeric_limits<double>::quiet_NaN();
        } else {
            sum[v] /= m[v];
        }
    }
    flags = CurvatureFlags::from_bits(std::move(bits));
    return sum;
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

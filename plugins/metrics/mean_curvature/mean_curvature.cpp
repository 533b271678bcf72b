// SPDX-License-Identifier: MIT
#include "mean_curvature.h"

#include <limits>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::curvature {

Normalization normalization_from(std::string_view name)
{
    if (name == "standard") {
        return Normalization::Standard;
    }
    if (name == "paper") {
        return Normalization::Paper;
    }
    throw ParamError("normalization: '" + std::string(name) + "' is not one of standard, paper");
}

std::vector<double> mean_curvature(const MeshNeighbourhood& nb, Normalization normalization,
                                   const std::vector<Vec3>& normals)
{
    const TriangleMesh& mesh = nb.mesh();
    if (normals.size() != mesh.n_vertices()) {
        throw InvalidInputError("mean curvature: " + std::to_string(normals.size()) +
                                " vertex normals for " + std::to_string(mesh.n_vertices()) +
                                " vertices");
    }
    std::vector<Vec3> sum(mesh.n_vertices());
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        const Face& t = mesh.faces[f];
        const Vec3* p[3] = {&mesh.positions[t[0]], &mesh.positions[t[1]], &mesh.positions[t[2]]};
        if (nb.face_collapsed(f)) {
            // A repeated corner: the face's area is zero wherever its vertices move.
            continue;
        }
        if (nb.face_degenerate(f)) {
            for (int i = 0; i < 3; ++i) {
                const int j = (i + 1) % 3, k = (i + 2) % 3;
                sum[t[i]] += cross(normals[t[i]], *p[k] - *p[j]);
            }
            continue;
        }
        // cot γ = (u · w) / |u × w|, and |u × w| is twice the area at every corner.
        const double twice_area = norm(cross(*p[1] - *p[0], *p[2] - *p[0]));
        double cot[3];
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            cot[i] = dot(*p[j] - *p[i], *p[k] - *p[i]) / twice_area;
        }
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            // Edge ij is opposite corner k, edge ik opposite corner j (eq. 4, one face's share).
            sum[t[i]] += cot[k] * (*p[i] - *p[j]) + cot[j] * (*p[i] - *p[k]);
        }
    }
    const auto& flags = nb.vertex_flags();
    const auto& area = nb.incident_area();
    // Standard divides by 4·A/3, the paper by 4A.
    const double scale = normalization == Normalization::Standard ? 0.75 : 0.25;
    std::vector<double> h(mesh.n_vertices());
    for (std::size_t v = 0; v < h.size(); ++v) {
        if (flags[v] & undefined_bits) {
            h[v] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        const double magnitude = scale * norm(sum[v]) / area[v];
        h[v] = dot(sum[v], normals[v]) < 0 ? -magnitude : magnitude;
    }
    return h;
}

std::vector<double> mean_curvature(const TriangleMesh& mesh, Normalization normalization,
                                   CurvatureFlags* flags, const std::vector<Vec3>* vertex_normals)
{
    const MeshNeighbourhood nb(mesh);
    if (flags) {
        *flags = nb.flags();
    }
    if (vertex_normals) {
        return mean_curvature(nb, normalization, *vertex_normals);
    }
    return mean_curvature(nb, normalization, meshdiff::vertex_normals(mesh));
}

}  // namespace meshdiff::curvature

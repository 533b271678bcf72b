// SPDX-License-Identifier: MIT
#include "gaussian_curvature.h"

#include <limits>
#include <numbers>

namespace meshdiff::curvature {

std::vector<double> angle_deficit(const MeshNeighbourhood& nb)
{
    const TriangleMesh& mesh = nb.mesh();
    std::vector<double> sum(mesh.n_vertices(), 0.0);
    for (const Face& t : mesh.faces) {
        // note: degenerate faces are kept: a zero-area cap contributes its angle π at the middle
        // corner, which is what keeps a flat neighbourhood at Δθ = 0.
        const auto theta =
            corner_angles(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
        for (int k = 0; k < 3; ++k) {
            sum[t[k]] += theta[k];
        }
    }
    const auto& flags = nb.vertex_flags();
    for (std::size_t v = 0; v < sum.size(); ++v) {
        if (has(flags[v], VertexFlag::Unreferenced)) {
            sum[v] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        // The boundary form of eq. 2: an open fan unrolls flat into a half plane.
        const double full =
            has(flags[v], VertexFlag::Boundary) ? std::numbers::pi : 2 * std::numbers::pi;
        sum[v] = full - sum[v];
    }
    return sum;
}

std::vector<double> gaussian_curvature(const MeshNeighbourhood& nb)
{
    std::vector<double> k = angle_deficit(nb);
    const auto& flags = nb.vertex_flags();
    const auto& area = nb.incident_area();
    for (std::size_t v = 0; v < k.size(); ++v) {
        // A > 0 wherever the vertex is neither degenerate nor unreferenced (MeshNeighbourhood).
        k[v] = (flags[v] & undefined_bits) ? std::numeric_limits<double>::quiet_NaN()
                                           : 3 * k[v] / area[v];
    }
    return k;
}

std::vector<double> gaussian_curvature(const TriangleMesh& mesh, CurvatureFlags* flags)
{
    const MeshNeighbourhood nb(mesh);
    if (flags) {
        *flags = nb.flags();
    }
    return gaussian_curvature(nb);
}

}  // namespace meshdiff::curvature

// SPDX-License-Identifier: MIT
#include "gaussian_curvature.h"

#include <limits>
#include <numbers>

#include "meshdiff/parallel.h"

namespace meshdiff::curvature {

std::vector<double> angle_deficit(const MeshNeighbourhood& nb, int threads)
{
    const TriangleMesh& mesh = nb.mesh();
    const auto& flags = nb.vertex_flags();
    std::vector<double> out(mesh.n_vertices());
    parallel_for(
        out.size(), threads,
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t v = begin; v < end; ++v) {
                if (has(flags[v], VertexFlag::Unreferenced)) {
                    out[v] = std::numeric_limits<double>::quiet_NaN();
                    continue;
                }
                // Face order, corners in order within a face: the order of a face-by-face sum.
                double sum = 0;
                const auto faces = nb.faces_of(v);
                for (std::size_t i = 0; i < faces.size(); ++i) {
                    if (i > 0 && faces[i] == faces[i - 1]) {
                        continue;  // a repeated corner, added with the face's first
                    }
                    // note: degenerate faces are kept: a zero-area cap contributes its angle π at
                    // the middle corner, which is what keeps a flat neighbourhood at Δθ = 0.
                    const Face& t = mesh.faces[faces[i]];
                    for (int k = 0; k < 3; ++k) {
                        if (t[k] == v) {
                            sum += corner_angle(mesh.positions[t[0]], mesh.positions[t[1]],
                                                mesh.positions[t[2]], k);
                        }
                    }
                }
                // The boundary form of eq. 2: an open fan unrolls flat into a half plane.
                const double full =
                    has(flags[v], VertexFlag::Boundary) ? std::numbers::pi : 2 * std::numbers::pi;
                out[v] = full - sum;
            }
        },
        1024);
    return out;
}

std::vector<double> gaussian_curvature(const MeshNeighbourhood& nb, int threads)
{
    std::vector<double> k = angle_deficit(nb, threads);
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

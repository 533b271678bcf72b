// SPDX-License-Identifier: MIT
#include "view_proxy.h"

#include <meshoptimizer.h>

namespace meshdiff::gui {

ProxyMesh make_proxy(const TriangleMesh& mesh, std::size_t target_faces)
{
    ProxyMesh out;
    if (mesh.n_faces() <= 2 * target_faces || mesh.n_vertices() == 0) {
        return out;
    }
    std::vector<float> positions(3 * mesh.n_vertices());
    for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
        positions[3 * i] = float(mesh.positions[i].x);
        positions[3 * i + 1] = float(mesh.positions[i].y);
        positions[3 * i + 2] = float(mesh.positions[i].z);
    }
    std::vector<unsigned> indices(3 * mesh.n_faces());
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        for (int k = 0; k < 3; ++k) {
            indices[3 * f + k] = mesh.faces[f][k];
        }
    }
    std::vector<unsigned> kept(indices.size());
    // An error bound of 1 (relative to the mesh's extent) lets the sloppy pass reach the
    // target; the proxy only has to look right while it moves.
    const std::size_t n =
        meshopt_simplifySloppy(kept.data(), indices.data(), indices.size(), positions.data(),
                               mesh.n_vertices(), 3 * sizeof(float), 3 * target_faces, 1.0f);
    std::vector<std::uint32_t> to_proxy(mesh.n_vertices(), UINT32_MAX);
    for (std::size_t i = 0; i + 2 < n; i += 3) {
        Face face{};
        for (int k = 0; k < 3; ++k) {
            const unsigned v = kept[i + k];
            if (to_proxy[v] == UINT32_MAX) {
                to_proxy[v] = static_cast<std::uint32_t>(out.to_full.size());
                out.to_full.push_back(v);
                out.mesh.positions.push_back(mesh.positions[v]);
            }
            face[k] = to_proxy[v];
        }
        out.mesh.faces.push_back(face);
    }
    return out;
}

}  // namespace meshdiff::gui

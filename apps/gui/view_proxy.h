// SPDX-License-Identifier: MIT
// The coarse stand-in drawn while the camera moves: software GL (Mesa's llvmpipe on remote
// machines) redraws three views of a 1M-triangle pair in about a second, a few frames per
// second; a proxy of ~30k triangles per view keeps a move fluid, and full resolution follows
// once the camera rests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"

namespace meshdiff::gui {

//! A simplified copy of a mesh and, per proxy vertex, the mesh vertex it is (so per-vertex
//! colours of the full mesh carry over).
struct ProxyMesh
{
    TriangleMesh mesh;
    std::vector<std::uint32_t> to_full;
};

//! \brief meshoptimizer's sloppy simplification of `mesh` to about `target_faces` triangles
//! (its vertices a subset of the mesh's, compacted). Empty (no faces) when the mesh has no
//! more than 2 × target_faces triangles: then the mesh itself is cheap enough.
ProxyMesh make_proxy(const TriangleMesh& mesh, std::size_t target_faces);

//! The full mesh's per-vertex values at the proxy's vertices.
template <class T>
std::vector<T> gather(const std::vector<T>& full, const ProxyMesh& proxy)
{
    std::vector<T> out;
    out.reserve(proxy.to_full.size());
    for (const std::uint32_t v : proxy.to_full) {
        out.push_back(full[v]);
    }
    return out;
}

}  // namespace meshdiff::gui

// SPDX-License-Identifier: MIT
// simplifier.vertex_clustering: uniform vertex clustering (Rossignac & Borrel, "Multi-resolution
// 3D approximations for rendering complex scenes", 1993). The bounding box is cut into cubic
// cells; the vertices of a cell merge into their mean, and faces whose corners merged vanish.
// Every vertex moves by at most the cell's diagonal, which is the bound a max-error target sets.
#pragma once

#include <cstddef>

#include <meshdiff/progress.h>
#include <meshdiff/simplifier.h>

namespace vertex_clustering {

//! \brief Clusters with cubic cells of side `cell` (mesh units) anchored at the bounding box's
//! minimum. reported_error is the largest distance a vertex moved (<= sqrt(3) * cell).
//! \pre check_mesh(input), cell > 0. \throw meshdiff::Cancelled
meshdiff::SimplifyResult cluster(const meshdiff::TriangleMesh& input, double cell,
                                 meshdiff::Progress& progress);

//! \brief The clustering whose face count is nearest `target_faces`, by bisection on the cell
//! size in log scale (40 steps). Counts move in steps as cells change, so the target is met
//! only to a few per cent on meshes of a few thousand faces.
meshdiff::SimplifyResult simplify_to_faces(const meshdiff::TriangleMesh& input,
                                           std::size_t target_faces, meshdiff::Progress& progress);

}  // namespace vertex_clustering

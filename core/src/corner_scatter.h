// SPDX-License-Identifier: MIT
// Per-vertex sums over faces, in parallel and in the same order as a serial loop.
#pragma once

#include <cstdint>

#include "meshdiff/mesh.h"
#include "meshdiff/parallel.h"

namespace meshdiff::detail {

//! \brief Calls add(term(n), v) for every corner v of every face, in face order, with n the
//! face's doubled-area normal (b − a) × (c − a) of its corners a, b, c: each thread takes one
//! range of vertices and sees the corners in that range only; term is evaluated once per face
//! and range.
//!
//! So no two threads write the same per-vertex element, and every vertex receives its faces'
//! terms in face order, as a serial scatter adds them: sums are bit for bit the same at any
//! thread count. Each thread reads every face; the cross product is made once per face and
//! range that has a corner there.
template <class Term, class Add>
void for_corners_by_vertex_range(const TriangleMesh& mesh, int threads, const Term& term,
                                 const Add& add)
{
    const std::size_t nv = mesh.n_vertices();
    const int t = threads > 0 ? threads : hardware_threads();
    const std::size_t ranges = nv < 65536 ? 1 : static_cast<std::size_t>(t);
    parallel_for(
        ranges, static_cast<int>(ranges),
        [&](std::size_t rb, std::size_t re) {
            for (std::size_t r = rb; r < re; ++r) {
                const auto lo = static_cast<std::uint32_t>(nv * r / ranges);
                const std::uint32_t width = static_cast<std::uint32_t>(nv * (r + 1) / ranges) - lo;
                for (const Face& corners : mesh.faces) {
                    if (corners[0] - lo >= width && corners[1] - lo >= width &&
                        corners[2] - lo >= width) {
                        continue;
                    }
                    const Vec3& a = mesh.positions[corners[0]];
                    const auto value =
                        term(cross(mesh.positions[corners[1]] - a, mesh.positions[corners[2]] - a));
                    for (std::uint32_t v : corners) {
                        if (v - lo < width) {
                            add(value, v);
                        }
                    }
                }
            }
        },
        1);
}

}  // namespace meshdiff::detail

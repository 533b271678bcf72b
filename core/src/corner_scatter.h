// SPDX-License-Identifier: MIT
// Per-vertex sums over faces, in parallel and in the same order as a serial loop.
#pragma once

#include <cstdint>

#include "meshdiff/mesh.h"
#include "meshdiff/parallel.h"

namespace meshdiff::detail {

//! \brief Splits the vertices into one range per thread and calls body(f, lo, hi), in face
//! order, for every face f with a corner in [lo, hi), each range on its own thread.
//!
//! `body` adds into the vertices of [lo, hi) only, so no two threads write the same element
//! and every vertex receives its faces' terms in face order, as a serial scatter adds them:
//! the sums are bit for bit the same at any thread count. Each thread reads every face (a
//! fraction of the cost of the terms, which are computed once per range that needs them).
template <class Body>
void for_faces_by_vertex_range(const TriangleMesh& mesh, int threads, const Body& body)
{
    const std::size_t nv = mesh.n_vertices();
    const int t = threads > 0 ? threads : hardware_threads();
    const std::size_t ranges = nv < 65536 ? 1 : static_cast<std::size_t>(t);
    parallel_for(
        ranges, static_cast<int>(ranges),
        [&](std::size_t rb, std::size_t re) {
            for (std::size_t r = rb; r < re; ++r) {
                const auto lo = static_cast<std::uint32_t>(nv * r / ranges);
                const auto hi = static_cast<std::uint32_t>(nv * (r + 1) / ranges);
                const std::uint32_t width = hi - lo;
                for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
                    const Face& c = mesh.faces[f];
                    if (c[0] - lo < width || c[1] - lo < width || c[2] - lo < width) {
                        body(f, lo, hi);
                    }
                }
            }
        },
        1);
}

}  // namespace meshdiff::detail

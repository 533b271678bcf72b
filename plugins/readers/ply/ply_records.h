// SPDX-License-Identifier: MIT
// What the general element loops and the fixed-layout fast paths share (internal to
// reader.ply): the mesh being built and the progress interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"
#include "ply_layout.h"

namespace meshdiff::ply::detail {

constexpr std::uint64_t progress_every = 1u << 16;

struct Builder
{
    TriangleMesh mesh;
    std::uint64_t vertex_count = 0;  //!< from the header: indices are checked against it
    std::vector<std::vector<double>> vertex_values;
    std::vector<std::vector<double>> face_values;
    std::size_t polygons = 0;
    std::size_t strip_triangles = 0;
    bool any_polygon = false;
    int threads = 1;  //!< for the fixed-layout fast paths (ReadInput::threads)
};

}  // namespace meshdiff::ply::detail

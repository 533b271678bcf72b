// SPDX-License-Identifier: MIT
// Meshes and checks shared by the curvature metric tests.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/shapes.h"
#include "mesh_checks.h"

namespace meshdiff::test {

// An icosphere with more vertices than one parallel chunk, and every kind of defect: a pinch
// (a second sphere sharing one vertex), a zero-area cap, a face with a repeated corner and an
// unreferenced vertex.
inline TriangleMesh defect_sphere()
{
    TriangleMesh m = pinched_spheres(1);
    const auto n = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back((m.positions[m.faces[5][0]] + m.positions[m.faces[5][1]]) * 0.5);
    m.faces.push_back({m.faces[5][0], m.faces[5][1], n});
    m.faces.push_back({m.faces[9][0], m.faces[9][0], m.faces[9][2]});
    m.positions.push_back({9, 9, 9});
    return m;
}

//! Equal to the last bit, NaN equal to NaN.
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
               return (std::isnan(x) && std::isnan(y)) ||
                      std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
           });
}

}  // namespace meshdiff::test

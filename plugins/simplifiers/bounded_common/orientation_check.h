// SPDX-License-Identifier: MIT
// The no-flip rule both simplifiers apply to every face they create: its normal must agree
// with the input face closest to its centroid, the same test metric users (and
// tests/support/simplifier_checks.h) apply to the result.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff::bounded {

//! \brief The input's closest point to the centroid of `f` (corners: input vertices, so the
//! nearest corner bounds the search radius and prunes the search).
inline ClosestPoint closest_to_centroid(const TriangleMesh& input, const TriangleBvh& index,
                                        const Face& f)
{
    const Vec3& a = input.positions[f[0]];
    const Vec3& b = input.positions[f[1]];
    const Vec3& c = input.positions[f[2]];
    const Vec3 centre = (a + b + c) / 3.0;
    const double radius = std::sqrt(std::min({squared_norm(centre - a), squared_norm(centre - b),
                                              squared_norm(centre - c)})) *
                              (1 + 1e-9) +
                          1e-300;
    const ClosestPoint q = index.closest(centre, radius);
    return q.face != no_face ? q : index.closest(centre);
}

//! \brief True when every face of `faces` (corners: input vertices) has a normal with a
//! positive dot product with the unit normal of the input face closest to its centroid;
//! `max_distance` gets the largest centroid distance to the input.
//! \param input_normals face_normals(input). \param index TriangleBvh(input).
inline bool agree_with_input(const TriangleMesh& input, const TriangleBvh& index,
                             const std::vector<Vec3>& input_normals, const std::vector<Face>& faces,
                             double& max_distance)
{
    max_distance = 0;
    for (const Face& f : faces) {
        const Vec3& a = input.positions[f[0]];
        const ClosestPoint q = closest_to_centroid(input, index, f);
        const Vec3 n = cross(input.positions[f[1]] - a, input.positions[f[2]] - a);
        if (q.face == no_face || !(dot(n, input_normals[q.face]) > 0))
            return false;
        max_distance = std::max(max_distance, q.distance);
    }
    return true;
}

}  // namespace meshdiff::bounded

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

//! \brief The input's closest point to the centroid of `f` (corners: input vertices).
//! `face_at(v)` gives a face of the input at input vertex v (no_face: none): the query starts from
//! the one at f's first corner (TriangleBvh::closest_from: the same answer as closest(), found
//! with a tight bound from the start, as that face is at most |centroid - corner| away).
template <class FaceAt>
ClosestPoint closest_to_centroid(const TriangleMesh& input, const TriangleBvh& index, const Face& f,
                                 const FaceAt& face_at)
{
    const Vec3 centre =
        (input.positions[f[0]] + input.positions[f[1]] + input.positions[f[2]]) / 3.0;
    return index.closest_from(centre, face_at(f[0]));
}

//! \brief True when every face of `faces` (corners: input vertices) has a normal with a
//! positive dot product with the unit normal of the input face closest to its centroid;
//! `max_distance` gets the largest centroid distance to the input.
//! \param input_normals face_normals(input). \param index TriangleBvh(input).
//! \param face_at see closest_to_centroid.
template <class FaceAt>
bool agree_with_input(const TriangleMesh& input, const TriangleBvh& index,
                      const std::vector<Vec3>& input_normals, const std::vector<Face>& faces,
                      double& max_distance, const FaceAt& face_at)
{
    max_distance = 0;
    for (const Face& f : faces) {
        const Vec3& a = input.positions[f[0]];
        const ClosestPoint q = closest_to_centroid(input, index, f, face_at);
        const Vec3 n = cross(input.positions[f[1]] - a, input.positions[f[2]] - a);
        if (q.face == no_face || !(dot(n, input_normals[q.face]) > 0))
            return false;
        max_distance = std::max(max_distance, q.distance);
    }
    return true;
}

}  // namespace meshdiff::bounded

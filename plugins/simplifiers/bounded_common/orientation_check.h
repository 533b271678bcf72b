// SPDX-License-Identifier: MIT
// The no-flip rule both simplifiers apply to every face they create: its normal must agree
// with the input face closest to its centroid, the same test metric users (and
// tests/support/simplifier_checks.h) apply to the result.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff::bounded {

//! \brief The input's closest point to the centroid of `f` (corners: input vertices, so the
//! nearest corner bounds the search radius and prunes the search).
//! `vertex_face`, when not empty, gives a face of the input at each input vertex: the query then
//! starts from the face at f's first corner (TriangleBvh::closest_from: the same answer, found
//! with a tight bound from the start, as that face is at most |centroid - corner| away).
inline ClosestPoint closest_to_centroid(const TriangleMesh& input, const TriangleBvh& index,
                                        const Face& f,
                                        std::span<const std::uint32_t> vertex_face = {})
{
    const Vec3& a = input.positions[f[0]];
    const Vec3& b = input.positions[f[1]];
    const Vec3& c = input.positions[f[2]];
    const Vec3 centre = (a + b + c) / 3.0;
    if (!vertex_face.empty() && vertex_face[f[0]] != no_face)
        return index.closest_from(centre, vertex_face[f[0]]);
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
//! \param vertex_face see closest_to_centroid.
inline bool agree_with_input(const TriangleMesh& input, const TriangleBvh& index,
                             const std::vector<Vec3>& input_normals, const std::vector<Face>& faces,
                             double& max_distance, std::span<const std::uint32_t> vertex_face = {})
{
    max_distance = 0;
    for (const Face& f : faces) {
        const Vec3& a = input.positions[f[0]];
        const ClosestPoint q = closest_to_centroid(input, index, f, vertex_face);
        const Vec3 n = cross(input.positions[f[1]] - a, input.positions[f[2]] - a);
        if (q.face == no_face || !(dot(n, input_normals[q.face]) > 0))
            return false;
        max_distance = std::max(max_distance, q.distance);
    }
    return true;
}

}  // namespace meshdiff::bounded

namespace meshdiff::bounded {

//! A face at each vertex of `mesh` (the first that holds it), no_face for a vertex of none: the
//! hints of closest_to_centroid.
inline std::vector<std::uint32_t> first_face_of_vertices(const TriangleMesh& mesh)
{
    std::vector<std::uint32_t> out(mesh.n_vertices(), no_face);
    for (std::size_t f = mesh.n_faces(); f-- > 0;)
        for (std::uint32_t v : mesh.faces[f]) out[v] = static_cast<std::uint32_t>(f);
    return out;
}

}  // namespace meshdiff::bounded

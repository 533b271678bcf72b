// SPDX-License-Identifier: MIT
// The normal of a mesh at a closest point q that does not depend on which of the faces sharing
// q the query returned: the angle-weighted pseudo-normal of Bærentzen & Aanæs (2005), "Signed
// distance computation using the angle weighted pseudonormal", IEEE TVCG 11(3). For a closed,
// consistently oriented manifold, (p − q) · n'(q) > 0 exactly when p is outside (their
// Theorem 1), which is what the sign of signed_distance and the normal check (DESIGN §3) need.
#pragma once

#include <span>

#include "meshdiff/closest_point.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/vec3.h"

namespace meshdiff {

//! \brief Where on its face a closest point lies, from its barycentric coordinates (the
//! closest-point query writes exact zeros outside the face's interior region).
enum class FeatureKind { Face, Edge, Vertex };

//! The feature of q: Face when all three weights are > 0, Edge when one is <= 0, Vertex when two
//! are.
MESHDIFF_CORE_API FeatureKind feature_of(const ClosestPoint& q);

//! \brief n'(q), not normalised:
//!  - inside a face: the face's normal;
//!  - on an edge: the sum of the normals of every face that holds both ends of the edge
//!    (each face's angle there is π, so the angle weights are equal);
//!  - at a vertex: Σ α_f n_f over the faces f around the vertex, α_f the corner angle of f there.
//! Faces of zero area (zero normal) add nothing. Where the sum cancels (a fold, an
//! inconsistently oriented edge), the returned face's normal.
//! \param adjacency of the mesh q lies on. \param face_normals its unit face normals
//!        (face_normals()). \pre q.face is a face of adjacency.mesh().
MESHDIFF_CORE_API Vec3 pseudo_normal(const MeshAdjacency& adjacency,
                                     std::span<const Vec3> face_normals, const ClosestPoint& q);

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// The normal of a mesh at a closest point q that does not depend on which of the faces sharing
// q the query returned: the angle-weighted pseudo-normal of Bærentzen & Aanæs (2005), "Signed
// distance computation using the angle weighted pseudonormal", IEEE TVCG 11(3). For a closed,
// consistently oriented manifold, (p − q) · n'(q) > 0 exactly when p is outside (their
// Theorem 1), which is what the sign of signed_distance and the normal check (DESIGN §3) need.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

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
//! The same with each face normal computed from the mesh as face_normals() computes it (the
//! same bits), for a mesh whose face normals are not stored.
MESHDIFF_CORE_API Vec3 pseudo_normal(const MeshAdjacency& adjacency, const ClosestPoint& q);

//! The unit normal of face f, exactly as face_normals() gives it. \pre f < mesh.n_faces()
inline Vec3 face_unit_normal(const TriangleMesh& mesh, std::size_t f)
{
    const Face& t = mesh.faces[f];
    const Vec3& a = mesh.positions[t[0]];
    return normalized(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
}

//! \brief n'(q) of every pair of a set of comparison pairs, as pseudo_normal() gives it: the
//! face normal, read in place, for the pairs inside a face (almost all), and the pseudo-normals
//! of the few on an edge or at a vertex computed once, in parallel, and kept (24 bytes each, and
//! a 4-byte slot per pair),
//! so that the sign of signed_distance and the normal check read the same n'(q) at no second
//! cost. The face normals are computed where read (face_unit_normal), never stored: 24 bytes per
//! face of the mesh less, which at 50M faces is 1.2 GB. Holds a view of `pairs` and refers to
//! adjacency's mesh, which must outlive it.
class MESHDIFF_CORE_API PairNormals
{
public:
    //! \param threads 0 = all cores; the result does not depend on it.
    //! \pre every pair's face is no_face or a face of adjacency.mesh().
    PairNormals(std::span<const ClosestPoint> pairs, const MeshAdjacency& adjacency,
                int threads = 0);
    //! n'(q) of pair i; the zero vector for a pair with no face (it faces no way).
    //! \pre i < size().
    Vec3 operator[](std::size_t i) const
    {
        const ClosestPoint& q = pairs_[i];
        if (q.face == no_face) {
            return {0, 0, 0};
        }
        return q.bary[0] > 0 && q.bary[1] > 0 && q.bary[2] > 0 ? face_unit_normal(*mesh_, q.face)
                                                               : normals_[slot_[i]];
    }
    std::size_t size() const { return pairs_.size(); }

private:
    std::span<const ClosestPoint> pairs_;
    const TriangleMesh* mesh_;
    std::vector<std::uint32_t> slot_;  // per pair: its index in normals_ (edge or vertex pairs)
    std::vector<Vec3> normals_;        // the pseudo-normals of the edge and vertex pairs
};

}  // namespace meshdiff

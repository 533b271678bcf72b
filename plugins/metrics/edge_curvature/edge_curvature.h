// SPDX-License-Identifier: MIT
// metric.edge_curvature: the paper's edge curvature (§3.2, eq. 5; DESIGN §3).
//
//   for every edge with exactly two non-degenerate faces f1, f2 and ends a, b:
//       w = 1 / (π − ∠(n_f1, n_f2) + η)       ∠ = arccos(n_f1 · n_f2), the bend between normals
//       S[a] += w; S[b] += w; ++m[a]; ++m[b]
//   E_c[v] = S[v] / m[v]
#pragma once

#include <vector>

#include "meshdiff/mesh.h"
#include "mesh_neighbourhood.h"

namespace meshdiff::curvature {

//! \brief Edge curvature per vertex (1/radian), eq. 5: the mean over the m incident edges with
//! exactly two faces of 1 / (π − arccos(n_i1 · n_i2) + η), n_i1 and n_i2 the unit normals of the
//! edge's faces. A flat vertex gives 1/(π + η); a sharper crease gives more, up to 1/η for a
//! fold back onto itself.
//!
//! Edges with one face (boundary) or more than two (non-manifold) are not among the m, and
//! neither are edges with a degenerate face, whose normal is undefined.
//! The angle is computed as atan2(|n1 × n2|, n1 · n2), equal to arccos(n1 · n2) for unit normals
//! but accurate near 0, where arccos loses half the digits.
//! \param eta η of eq. 5 (the paper uses 0.1 to 1), > 0: keeps the value finite.
//! \param face_normals unit face normals (meshdiff::face_normals), one per face.
//! \param flags receives the neighbourhood's flags plus NoTwoFaceEdge at every referenced,
//!        non-degenerate vertex with m = 0.
//! \return one value per vertex: NaN exactly at degenerate, unreferenced and NoTwoFaceEdge
//!         vertices.
//! \param threads as for parallel_for (0 = all cores); the values do not depend on it.
//! \throw InvalidInputError when eta is not a positive finite number or face_normals has the
//!        wrong size.
std::vector<double> edge_curvature(const MeshNeighbourhood& neighbourhood, double eta,
                                   const std::vector<Vec3>& face_normals, CurvatureFlags& flags,
                                   int threads = 1);

//! \brief As above with the unit face normals computed on the way, by the expression of
//! meshdiff::face_normals (so the same values), without an array of one normal per face.
//! \throw InvalidInputError when eta is not a positive finite number.
std::vector<double> edge_curvature(const MeshNeighbourhood& neighbourhood, double eta,
                                   CurvatureFlags& flags, int threads = 1);

//! \brief As above for a mesh, building its neighbourhood; O(V + F log d).
//! \param flags when not null, receives the classification of every vertex.
//! \param face_normals when null, those of meshdiff::face_normals.
//! \throw InvalidInputError as above, and for an index out of range or a non-finite coordinate.
std::vector<double> edge_curvature(const TriangleMesh& mesh, double eta = 0.5,
                                   CurvatureFlags* flags = nullptr,
                                   const std::vector<Vec3>* face_normals = nullptr);

}  // namespace meshdiff::curvature

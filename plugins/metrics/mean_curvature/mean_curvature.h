// SPDX-License-Identifier: MIT
// metric.mean_curvature: discrete mean curvature by the cotangent formula (paper §3.2, eq. 4,
// after Desbrun et al.; DESIGN §3).
//
//   for every face (i, j, k), for each of its corners i:
//       L[i] += cot γ_k (p_i − p_j) + cot γ_j (p_i − p_k)    γ_x the angle at corner x
//   (summed over the faces this is Σ_j (cot α_ij + cot β_ij)(p_i − p_j) of eq. 4)
//   H[i] = sign(L[i] · n_i) |L[i]| / (4 A[i]/3)     standard (sphere of radius r: 1/r)
//   H[i] = sign(L[i] · n_i) |L[i]| / (4 A[i])       paper: eq. 4 as written, H/3
#pragma once

#include <string_view>
#include <utility>
#include <vector>

#include "meshdiff/mesh.h"
#include "mesh_neighbourhood.h"

namespace meshdiff::curvature {

//! The area eq. 4 divides by: the barycentric area A/3 (Standard, H → 1/r on a sphere of
//! radius r) or the full incident area A as the paper writes it (Paper, a third of Standard).
enum class Normalization { Standard, Paper };

//! \return the Normalization named by a `normalization` parameter ("standard" or "paper").
//! \throw ParamError for another name.
Normalization normalization_from(std::string_view name);

//! \brief The vertex flags of the mean curvature: the neighbourhood's, plus DegenerateNeighbour
//! on every vertex that is not otherwise undefined and touches a zero-area face that is not
//! collapsed.
std::vector<std::uint8_t> mean_curvature_flags(const MeshNeighbourhood& neighbourhood);

//! \brief Signed mean curvature per vertex (1/length), eq. 4.
//!
//! The magnitude is |Σ_j (cot α_ij + cot β_ij)(p_i − p_j)| / (4A/3) (or / 4A for Paper); the
//! sign is that of the sum's dot product with the vertex normal, so a sphere with outward
//! normals is positive (0 and a zero normal count as positive). Edges with one face contribute
//! their one cotangent and non-manifold edges all of theirs, so boundary and non-manifold
//! vertices keep a value; note that at a boundary vertex the sum also holds the in-plane
//! curvature of the boundary, which is why those vertices are flagged.
//! A zero-area face has no finite cotangents, and their limit depends on how the face
//! degenerated (on a crease, a T-junction's sliver taken as n_i × (p_k − p_j) gave |H| = 0 where
//! the cotangent formula without the sliver gives 9.03): a vertex it touches is undefined (NaN,
//! flagged DegenerateNeighbour, see mean_curvature_flags). Collapsed faces (a repeated corner
//! index) have zero area wherever their vertices move and add nothing.
//! \param vertex_normals unit vertex normals (meshdiff::vertex_normals), one per vertex.
//! \pre vertex_normals.size() == neighbourhood.mesh().n_vertices()
//! \return one value per vertex: NaN exactly where mean_curvature_flags has an undefined bit
//!         (degenerate, unreferenced, next to a zero-area face), never ±inf.
//! \param threads as for parallel_for (0 = all cores); the values do not depend on it.
//! \param flags when not null, receives the mean_curvature_flags the values were made with.
//! \throw InvalidInputError when vertex_normals has the wrong size.
std::vector<double> mean_curvature(const MeshNeighbourhood& neighbourhood,
                                   Normalization normalization,
                                   const std::vector<Vec3>& vertex_normals, int threads = 1,
                                   std::vector<std::uint8_t>* flags = nullptr);

//! Both normalizations from one pass (normalization=both): {standard, paper}, each bit for bit
//! what mean_curvature() gives for it. \throw as mean_curvature.
std::pair<std::vector<double>, std::vector<double>> mean_curvature_both(
    const MeshNeighbourhood& neighbourhood, const std::vector<Vec3>& vertex_normals,
    int threads = 1, std::vector<std::uint8_t>* flags = nullptr);

//! \brief As above for a mesh, building its neighbourhood; O(V + F log d).
//! \param flags when not null, receives the classification of every vertex.
//! \param vertex_normals when null, the area-weighted normals of meshdiff::vertex_normals.
//! \throw InvalidInputError for an index out of range, a non-finite coordinate or normals of
//!        the wrong size.
std::vector<double> mean_curvature(const TriangleMesh& mesh,
                                   Normalization normalization = Normalization::Standard,
                                   CurvatureFlags* flags = nullptr,
                                   const std::vector<Vec3>* vertex_normals = nullptr);

}  // namespace meshdiff::curvature

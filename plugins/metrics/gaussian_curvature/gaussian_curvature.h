// SPDX-License-Identifier: MIT
// metric.gaussian_curvature: discrete Gaussian curvature by the angle deficit (paper §3.2,
// eqs. 2-3; DESIGN §3).
//
//   for every face, for every corner i:   Σθ[i] += θ_i            (corner_angles)
//   Δθ[v] = 2π − Σθ[v]        (π − Σθ[v] on a boundary vertex)   eq. 2
//   K[v]  = Δθ[v] / (A[v]/3)  A = area of the incident triangles eq. 3 with ρ = 3
#pragma once

#include <vector>

#include "meshdiff/mesh.h"
#include "mesh_neighbourhood.h"

namespace meshdiff::curvature {

//! \brief Angle deficit Δθ per vertex (radians): 2π − Σθ_i over the incident corners, π − Σθ_i
//! on a boundary vertex (eq. 2). Non-manifold vertices use the same formula over all their faces.
//! On a closed mesh Σ Δθ = 2π χ exactly (discrete Gauss–Bonnet).
//! \return one value per vertex; NaN for unreferenced vertices only (a degenerate vertex keeps
//!         its deficit, which has no area to divide).
//! \param threads as for parallel_for (0 = all cores); the values do not depend on it.
std::vector<double> angle_deficit(const MeshNeighbourhood& neighbourhood, int threads = 1);

//! \brief Gaussian curvature per vertex, K = Δθ / (A/3) (eq. 3 with ρ = 3), in 1/length².
//! A sphere of radius r gives K → 1/r². Boundary vertices use the boundary deficit and keep
//! their value; non-manifold vertices keep a value over all incident faces.
//! \return one value per vertex: NaN exactly at degenerate and unreferenced vertices (never
//!         ±inf); finite but huge values at tiny areas are left as they are.
//! \param threads as for parallel_for (0 = all cores); the values do not depend on it.
std::vector<double> gaussian_curvature(const MeshNeighbourhood& neighbourhood, int threads = 1);

//! \brief As above for a mesh, building its neighbourhood; O(V + F log d).
//! \param flags when not null, receives the classification of every vertex.
//! \throw InvalidInputError for an index out of range or a non-finite coordinate.
std::vector<double> gaussian_curvature(const TriangleMesh& mesh, CurvatureFlags* flags = nullptr);

}  // namespace meshdiff::curvature

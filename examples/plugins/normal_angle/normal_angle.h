// SPDX-License-Identifier: MIT
// metric.normal_angle: the angle between BASE's vertex normal at p and OTHER's normal at p's
// comparison point q, the barycentric blend of OTHER's vertex normals on q's face (paper §3.4's
// attribute transfer, applied to normals). It sees what distances miss: a simplified surface
// that stays close but turns its facets.
#pragma once

#include <span>
#include <vector>

#include <meshdiff/closest_point.h>
#include <meshdiff/mesh.h>
#include <meshdiff/progress.h>

namespace normal_angle {

//! \brief Per BASE vertex, the angle in degrees in [0, 180]; NaN where a normal is zero (an
//! unreferenced vertex, a zero-area star) or the vertex has no pair.
//! \pre base_normals has one normal per vertex of the base mesh (pairs.size() of them);
//!      other_normals one per vertex of `other`; pairs index faces of `other`.
//! \throw meshdiff::Cancelled
std::vector<double> angles_deg(const std::vector<meshdiff::Vec3>& base_normals,
                               const meshdiff::TriangleMesh& other,
                               const std::vector<meshdiff::Vec3>& other_normals,
                               std::span<const meshdiff::ClosestPoint> pairs, int threads,
                               meshdiff::Progress& progress);

}  // namespace normal_angle

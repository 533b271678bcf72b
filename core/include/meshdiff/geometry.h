// SPDX-License-Identifier: MIT
// Per-element geometric quantities shared by metrics, correspondence and mappings.
#pragma once

#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"

namespace meshdiff {

//! Unit face normals (right-hand rule); the zero vector for a zero-area face.
MESHDIFF_CORE_API std::vector<Vec3> face_normals(const TriangleMesh& mesh);
//! Unit vertex normals: area-weighted sum of incident face normals (the zero vector for an
//! unreferenced vertex or one whose faces cancel). Summed in face order on up to `threads`
//! threads (0 = all cores): the same bits at any count.
MESHDIFF_CORE_API std::vector<Vec3> vertex_normals(const TriangleMesh& mesh, int threads = 1);
//! Barycentric vertex areas: a third of the area of each incident triangle (A/3 in DESIGN §3),
//! summed like vertex_normals.
MESHDIFF_CORE_API std::vector<double> vertex_areas(const TriangleMesh& mesh, int threads = 1);
//! Sum of triangle areas.
MESHDIFF_CORE_API double surface_area(const TriangleMesh& mesh);

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// Independent checks of mesh properties for tests (brute force, no plugin code).
#pragma once

#include "meshdiff/mesh.h"

namespace meshdiff::test {

//! Every edge used exactly twice, once in each direction: closed and consistently oriented.
bool closed_and_oriented(const TriangleMesh& m);
//! V − E + F with E = 3F/2 (valid for closed meshes).
long closed_euler_characteristic(const TriangleMesh& m);
//! Σ v0·(v1×v2)/6: the enclosed volume of a closed, outward-oriented mesh.
double enclosed_volume(const TriangleMesh& m);
//! Σ triangle areas.
double total_area(const TriangleMesh& m);
//! The generalised winding number of a closed, outward-oriented mesh around p: Σ of the solid
//! angles of its triangles seen from p over 4π (Van Oosterom & Strackee 1983), 1 inside and 0
//! outside. An inside test independent of any closest point or normal.
double winding_number(const TriangleMesh& m, const Vec3& p);

//! A unit icosphere (4 subdivisions) and a 0.5 one (`small_subdivisions`) centred at
//! (1.5, 0, 0) that shares the first one's vertex 0: one pinched, non-manifold vertex.
TriangleMesh pinched_spheres(int small_subdivisions);

//! Every vertex moved along its radial direction (from the origin) by a uniform random amount
//! in [-a, a], drawn from `seed`.
TriangleMesh radial_noise(TriangleMesh m, double a, unsigned seed);

//! A rigid motion: rotation about the axis (1, 2, 3) by 0.7 rad, then translation (3, -2, 5).
TriangleMesh rigidly_moved(TriangleMesh m);

}  // namespace meshdiff::test

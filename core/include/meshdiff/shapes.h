// SPDX-License-Identifier: MIT
// Analytic shapes with known area, volume and curvature, for tests and built-in data [PMP shapes].
// Every shape is a closed (or, for the plane, open) consistently oriented manifold with outward
// normals, its vertices welded.
#pragma once

#include <cstddef>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"

namespace meshdiff::shapes {

//! Icosahedron subdivided `subdivisions` times (each step x4 faces), projected onto the sphere.
//! 20·4^k faces, 10·4^k + 2 vertices. \pre radius > 0, subdivisions <= 10.
MESHDIFF_CORE_API TriangleMesh icosphere(double radius = 1.0, int subdivisions = 3);
//! Latitude-longitude sphere: `slices` around, `stacks` from pole to pole.
//! 2·slices·(stacks−1) faces. \pre slices >= 3, stacks >= 2.
MESHDIFF_CORE_API TriangleMesh uv_sphere(double radius = 1.0, int slices = 32, int stacks = 16);
//! Torus around z: tube centre at distance `major` from the axis, tube radius `minor`.
//! `n_major` segments around the axis and `n_minor` around the tube; 2·n_major·n_minor faces.
//! \pre major > minor > 0, n_major >= 3, n_minor >= 3.
MESHDIFF_CORE_API TriangleMesh torus(double major = 1.0, double minor = 0.3, int n_major = 48,
                                     int n_minor = 24);
//! Axis-aligned cube of edge `size` centred at the origin, each face an n×n grid;
//! 12·n² faces. \pre size > 0, n >= 1.
MESHDIFF_CORE_API TriangleMesh cube(double size = 1.0, int n = 1);
//! Open square [0,size]² in the plane z = 0 as an nx × ny grid of quads, 2·nx·ny faces, normal +z.
//! \pre nx, ny >= 1.
MESHDIFF_CORE_API TriangleMesh plane_grid(int nx = 10, int ny = 10, double size = 1.0);

//! Analytic truths. Torus angle v is measured around the tube, v = 0 on the outer equator.
constexpr double pi = 3.14159265358979323846;
constexpr double sphere_area(double r)
{
    return 4 * pi * r * r;
}
constexpr double sphere_volume(double r)
{
    return 4.0 / 3.0 * pi * r * r * r;
}
constexpr double torus_area(double major, double minor)
{
    return 4 * pi * pi * major * minor;
}
constexpr double torus_volume(double major, double minor)
{
    return 2 * pi * pi * major * minor * minor;
}
//! Gaussian curvature of the torus at tube angle v: cos v / (r (R + r cos v)).
MESHDIFF_CORE_API double torus_gaussian_curvature(double major, double minor, double v);
//! Mean curvature (outward normal, sphere positive): (R + 2 r cos v) / (2 r (R + r cos v)).
MESHDIFF_CORE_API double torus_mean_curvature(double major, double minor, double v);
//! Tube angle v of a point near the torus surface.
MESHDIFF_CORE_API double torus_tube_angle(double major, const Vec3& p);

}  // namespace meshdiff::shapes

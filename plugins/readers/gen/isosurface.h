// SPDX-License-Identifier: MIT
// Isosurface extraction of a built-in analytic scalar field: the stand-in for the paper's
// wind-tunnel isosurface case study (§5.3).
#pragma once

#include <functional>

#include "meshdiff/mesh.h"

namespace meshdiff::gen {

//! A scalar field over space; the surface is where it equals the iso value.
using ScalarFunction = std::function<double(const Vec3&)>;

//! \brief The built-in field: four Gaussian blobs, two of which overlap so that the surface has
//! a saddle-shaped neck between them, plus a ring blob (genus 1). Inside is where f > 0.5.
double demo_field(const Vec3& p);

//! \brief Extracts the iso = `iso` surface of `f` over the cube [lo, hi]³ sampled at
//! `resolution`³ cells, by marching cubes with each cube split into six tetrahedra
//! (Freudenthal/Kuhn split, the tetrahedral variant of Lorensen & Cline 1987).
//!
//! The tetrahedral split has no ambiguous cases, so the result is a closed, consistently
//! oriented 2-manifold wherever the surface stays inside the box: the property the genus and
//! volume tests need. Vertices lie on grid edges (linear interpolation) and are shared between
//! neighbouring cells. Normals point from inside (f > iso) to outside.
//! \pre resolution in [2, 4096], lo < hi. \throw InvalidInputError otherwise.
TriangleMesh marching_tetrahedra(const ScalarFunction& f, double iso, double lo, double hi,
                                 int resolution);

}  // namespace meshdiff::gen

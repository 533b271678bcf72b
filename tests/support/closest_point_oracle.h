// SPDX-License-Identifier: MIT
// An independent closest point of a triangle, for the tests of closest_point_on_triangle and of
// the BVH (brute force, no core code).
#pragma once

#include "meshdiff/vec3.h"

namespace meshdiff::test {

//! Distance from p to triangle (a, b, c): project onto the plane, keep it if inside (barycentric
//! signs), otherwise the closest of the three edges (each by clamped projection).
double brute_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

//! Expects |got - want| <= 1e-12 · max(1, |want|).
void expect_rel(double got, double want);

}  // namespace meshdiff::test

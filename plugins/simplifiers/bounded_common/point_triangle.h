// SPDX-License-Identifier: MIT
// Squared distance from a point to a triangle, the inner loop of both simplifiers' error
// tracking (no barycentric output, no square root: cheaper than closest_point_on_triangle).
#pragma once

#include <algorithm>

#include "meshdiff/vec3.h"

namespace meshdiff::bounded {

//! \brief Squared distance from p to the segment [a, b] (a == b allowed).
inline double point_segment_sq(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len = squared_norm(ab);
    const double t = len > 0 ? std::clamp(dot(p - a, ab) / len, 0.0, 1.0) : 0.0;
    return squared_norm(p - (a + ab * t));
}

//! \brief Squared distance from p to triangle (a, b, c), by the Voronoi regions of Ericson,
//! Real-Time Collision Detection §5.1.5. A zero-area (collinear) triangle is the union of its
//! edges.
inline double point_triangle_sq(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const Vec3 n = cross(ab, ac);
    if (!(squared_norm(n) > 1e-24 * squared_norm(ab) * squared_norm(ac))) {
        // Collinear or repeated corners: the Voronoi regions below are undefined.
        return std::min(
            {point_segment_sq(p, a, b), point_segment_sq(p, b, c), point_segment_sq(p, c, a)});
    }
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return squared_norm(ap);
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return squared_norm(bp);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double den = d1 - d3;
        return den > 0 ? squared_norm(ap - ab * (d1 / den)) : squared_norm(ap);
    }
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return squared_norm(cp);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double den = d2 - d6;
        return den > 0 ? squared_norm(ap - ac * (d2 / den)) : squared_norm(ap);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double den = (d4 - d3) + (d5 - d6);
        return den > 0 ? squared_norm(bp - (c - b) * ((d4 - d3) / den)) : squared_norm(bp);
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) {
        return std::min(
            {point_segment_sq(p, a, b), point_segment_sq(p, b, c), point_segment_sq(p, c, a)});
    }
    const double v = vb / sum, w = vc / sum;
    return squared_norm(ap - ab * v - ac * w);
}

}  // namespace meshdiff::bounded

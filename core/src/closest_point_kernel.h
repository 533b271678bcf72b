// SPDX-License-Identifier: MIT
// The closest point of a triangle, internal to core: included by closest_point.cpp (the exported
// closest_point_on_triangle) and triangle_bvh.cpp (the BVH's leaf tests). Internal linkage on
// purpose: each of the two translation units gets its own copy to inline, as when both were one
// file (the exported function can be interposed, so the compiler may not inline it), and the
// hot leaf test stays as fast.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "meshdiff/closest_point.h"
#include "meshdiff/vec3.h"

namespace meshdiff {

namespace {

ClosestPoint on_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double len2 = squared_norm(ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    ClosestPoint c;
    c.distance = norm(p - (a + t * ab));
    c.bary = {1 - t, t, 0};
    return c;
}

// Zero-area triangles (collinear or coincident corners): the closest of the three edges.
ClosestPoint degenerate_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    ClosestPoint best = on_segment(p, a, b);
    ClosestPoint bc = on_segment(p, b, c);
    if (bc.distance < best.distance) {
        best = bc;
        best.bary = {0, bc.bary[0], bc.bary[1]};
    }
    ClosestPoint ca = on_segment(p, c, a);
    if (ca.distance < best.distance) {
        best = ca;
        best.bary = {ca.bary[1], 0, ca.bary[0]};
    }
    return best;
}

ClosestPoint vertex_result(const Vec3& p, const Vec3& q, double u, double v, double w)
{
    ClosestPoint c;
    c.distance = norm(p - q);
    c.bary = {u, v, w};
    return c;
}

//! \brief Thin triangles (needles and caps): the closest of the three edges, or the projection
//! onto the plane when it falls inside, tested with one edge function per edge taken from that
//! edge's own corner. Every candidate is a point of the triangle, and each test loses only
//! rounding of its own edge's size, where Ericson's region tests lose |ab×ac|² against
//! |ab|²|ap|² and misclassify (an error of 1e-4 on a unit triangle of area 1e-17 was seen).
ClosestPoint thin_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                          const Vec3& normal)
{
    ClosestPoint best = degenerate_closest(p, a, b, c);
    const double len = norm(normal);
    if (!(len > 0) || !std::isfinite(len)) {
        return best;
    }
    const Vec3 n = normal / len;
    const Vec3 q = p - dot(n, p - a) * n;
    const double ea = dot(n, cross(b - a, q - a));
    const double eb = dot(n, cross(c - b, q - b));
    const double ec = dot(n, cross(a - c, q - c));
    if (ea >= 0 && eb >= 0 && ec >= 0) {
        const double d = norm(p - q);
        if (d < best.distance) {
            // Barycentric weights from the edge functions (each proportional to the opposite
            // sub-triangle's area).
            const double sum = ea + eb + ec;
            best.distance = d;
            best.bary = sum > 0 ? std::array<double, 3>{eb / sum, ec / sum, ea / sum}
                                : std::array<double, 3>{1, 0, 0};
        }
    }
    return best;
}

//! Whether Ericson's region tests are exact enough for (a, b, c): not zero-area, and not thin.
//! Ericson's tests cancel when the triangle is thin: |ab×ac|² below 1e-6 of the longest edge's
//! |e|⁴ (an angle under 0.06° at a, or a cap) goes the robust way.
inline bool is_regular(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a;
    const double cross2 = squared_norm(cross(ab, ac));
    const double longest2 = std::max({squared_norm(ab), squared_norm(ac), squared_norm(c - b)});
    return cross2 > 0 && !(cross2 <= 1e-6 * longest2 * longest2);
}

//! Ericson, Real-Time Collision Detection, §5.1.5: classify p against the Voronoi regions of
//! the corners, then the edges, then the face. \pre is_regular(a, b, c).
[[gnu::always_inline]] inline ClosestPoint closest_on_regular(const Vec3& p, const Vec3& a,
                                                              const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) {
        return vertex_result(p, a, 1, 0, 0);
    }
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) {
        return vertex_result(p, b, 0, 1, 0);
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return vertex_result(p, a + v * ab, 1 - v, v, 0);
    }
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) {
        return vertex_result(p, c, 0, 0, 1);
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return vertex_result(p, a + w * ac, 1 - w, 0, w);
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return vertex_result(p, b + w * (c - b), 0, 1 - w, w);
    }
    const double denom = va + vb + vc;
    if (!(denom > 0) || !std::isfinite(denom)) {
        return degenerate_closest(p, a, b, c);
    }
    const double v = vb / denom, w = vc / denom;
    return vertex_result(p, a + v * ab + w * ac, 1 - v - w, v, w);
}

//! The body of closest_point_on_triangle, inlined into the BVH's leaf tests (the exported
//! function can be interposed, so the compiler may not inline it).
[[gnu::always_inline]] inline ClosestPoint closest_on_triangle(const Vec3& p, const Vec3& a,
                                                               const Vec3& b, const Vec3& c)
{
    if (is_regular(a, b, c)) {
        return closest_on_regular(p, a, b, c);
    }
    const Vec3 normal = cross(b - a, c - a);
    if (!(squared_norm(normal) > 0)) {
        return degenerate_closest(p, a, b, c);
    }
    return thin_closest(p, a, b, c, normal);
}

}  // namespace

}  // namespace meshdiff

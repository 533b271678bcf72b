// SPDX-License-Identifier: MIT
// Garland–Heckbert plane quadrics (SIGGRAPH 1997), shared by simplifier.quadric (its collapse
// costs and placement) and simplifier.envelope (only to order its candidate collapses; its
// error bound never depends on them). Header-only: every call is in a hot loop and inlines.
#pragma once

#include <cmath>

#include "meshdiff/vec3.h"

namespace meshdiff::simplifier_common {

//! Symmetric plane quadric (GH eq. 2): Q(p) = pᵀAp + 2bᵀp + c, with w the summed plane weights.
struct Quadric
{
    double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
    double b0 = 0, b1 = 0, b2 = 0, c = 0, w = 0;

    //! Adds the plane n·x + d = 0 (unit n) with weight `weight`, term by term as GH accumulate.
    void add_plane(const Vec3& n, double d, double weight)
    {
        a00 += weight * n.x * n.x;
        a01 += weight * n.x * n.y;
        a02 += weight * n.x * n.z;
        a11 += weight * n.y * n.y;
        a12 += weight * n.y * n.z;
        a22 += weight * n.z * n.z;
        b0 += weight * d * n.x;
        b1 += weight * d * n.y;
        b2 += weight * d * n.z;
        c += weight * d * d;
        w += weight;
    }
    //! The plane through `point` with unit normal `n`, weighted by `weight` (an area): the
    //! unweighted terms first, then scaled (simplifier.envelope's rounding; see expanded()).
    static Quadric plane(const Vec3& n, const Vec3& point, double weight)
    {
        const double d = -dot(n, point);
        Quadric r;
        r.a00 = n.x * n.x * weight;
        r.a01 = n.x * n.y * weight;
        r.a02 = n.x * n.z * weight;
        r.a11 = n.y * n.y * weight;
        r.a12 = n.y * n.z * weight;
        r.a22 = n.z * n.z * weight;
        r.b0 = n.x * d * weight;
        r.b1 = n.y * d * weight;
        r.b2 = n.z * d * weight;
        r.c = d * d * weight;
        r.w = weight;
        return r;
    }
    Quadric& operator+=(const Quadric& o)
    {
        a00 += o.a00;
        a01 += o.a01;
        a02 += o.a02;
        a11 += o.a11;
        a12 += o.a12;
        a22 += o.a22;
        b0 += o.b0;
        b1 += o.b1;
        b2 += o.b2;
        c += o.c;
        w += o.w;
        return *this;
    }
    double eval(const Vec3& p) const
    {
        const double ax = a00 * p.x + a01 * p.y + a02 * p.z;
        const double ay = a01 * p.x + a11 * p.y + a12 * p.z;
        const double az = a02 * p.x + a12 * p.y + a22 * p.z;
        return p.x * ax + p.y * ay + p.z * az + 2 * (b0 * p.x + b1 * p.y + b2 * p.z) + c;
    }
    //! Q(p) summed term by term (pᵀAp expanded): simplifier.envelope orders its collapses with
    //! this rounding, eval() is simplifier.quadric's. The two differ in the last bits, and both
    //! are kept so that each simplifier's output stays the same bit for bit.
    double expanded(const Vec3& p) const
    {
        return a00 * p.x * p.x + 2 * a01 * p.x * p.y + 2 * a02 * p.x * p.z + a11 * p.y * p.y +
               2 * a12 * p.y * p.z + a22 * p.z * p.z + 2 * (b0 * p.x + b1 * p.y + b2 * p.z) + c;
    }
    //! Minimiser of Q (A x = −b) by Cramer's rule; false when A is near singular relative to
    //! its trace (then the minimiser is not unique or numerically meaningless).
    bool minimiser(Vec3& x) const
    {
        const double c00 = a11 * a22 - a12 * a12;
        const double c01 = a02 * a12 - a01 * a22;
        const double c02 = a01 * a12 - a02 * a11;
        const double det = a00 * c00 + a01 * c01 + a02 * c02;
        const double trace = a00 + a11 + a22;
        if (!(std::abs(det) > 1e-12 * trace * trace * trace))
            return false;
        const double c11 = a00 * a22 - a02 * a02;
        const double c12 = a01 * a02 - a00 * a12;
        const double c22 = a00 * a11 - a01 * a01;
        const double inv = -1.0 / det;
        x = {(c00 * b0 + c01 * b1 + c02 * b2) * inv, (c01 * b0 + c11 * b1 + c12 * b2) * inv,
             (c02 * b0 + c12 * b1 + c22 * b2) * inv};
        return is_finite(x);
    }
};

inline Quadric operator+(Quadric a, const Quadric& b)
{
    a += b;
    return a;
}

}  // namespace meshdiff::simplifier_common

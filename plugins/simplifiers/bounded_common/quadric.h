// SPDX-License-Identifier: MIT
// Garland–Heckbert plane quadrics (SIGGRAPH 1997), used by simplifier.envelope only to order
// its candidate collapses; the error bound never depends on them.
#pragma once

#include <array>

#include "meshdiff/vec3.h"

namespace meshdiff::bounded {

//! \brief Sum of squared distances to weighted planes, Q(p) = pᵀAp + 2b·p + c (mesh units²).
struct Quadric
{
    std::array<double, 10> q{};  // a00 a01 a02 a11 a12 a22 b0 b1 b2 c

    //! The plane through `point` with unit normal `n`, weighted by `weight` (an area).
    static Quadric plane(const Vec3& n, const Vec3& point, double weight)
    {
        const double d = -dot(n, point);
        Quadric r;
        r.q = {n.x * n.x, n.x * n.y, n.x * n.z, n.y * n.y, n.y * n.z,
               n.z * n.z, n.x * d,   n.y * d,   n.z * d,   d * d};
        for (double& x : r.q) x *= weight;
        return r;
    }
    Quadric& operator+=(const Quadric& o)
    {
        for (std::size_t i = 0; i < q.size(); ++i) q[i] += o.q[i];
        return *this;
    }
    double operator()(const Vec3& p) const
    {
        return q[0] * p.x * p.x + 2 * q[1] * p.x * p.y + 2 * q[2] * p.x * p.z + q[3] * p.y * p.y +
               2 * q[4] * p.y * p.z + q[5] * p.z * p.z +
               2 * (q[6] * p.x + q[7] * p.y + q[8] * p.z) + q[9];
    }
};

}  // namespace meshdiff::bounded

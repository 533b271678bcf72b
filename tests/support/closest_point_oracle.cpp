// SPDX-License-Identifier: MIT
#include "closest_point_oracle.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace meshdiff::test {

double brute_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    auto seg = [&](const Vec3& s, const Vec3& t) {
        const Vec3 d = t - s;
        const double l2 = dot(d, d);
        const double u = l2 > 0 ? std::clamp(dot(p - s, d) / l2, 0.0, 1.0) : 0.0;
        return norm(p - (s + u * d));
    };
    double best = std::min({seg(a, b), seg(b, c), seg(c, a)});
    const Vec3 n = cross(b - a, c - a);
    const double n2 = dot(n, n);
    if (n2 > 0) {
        const Vec3 q = p - (dot(p - a, n) / n2) * n;
        const double u = dot(cross(c - b, q - b), n), v = dot(cross(a - c, q - c), n),
                     w = dot(cross(b - a, q - a), n);
        if (u >= 0 && v >= 0 && w >= 0) {
            best = std::min(best, norm(p - q));
        }
    }
    return best;
}

void expect_rel(double got, double want)
{
    EXPECT_LE(std::abs(got - want), 1e-12 * std::max(1.0, std::abs(want))) << got << " vs " << want;
}

}  // namespace meshdiff::test

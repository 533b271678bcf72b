// SPDX-License-Identifier: MIT
#include "meshdiff/closest_point.h"

#include "closest_point_kernel.h"

namespace meshdiff {

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    return closest_on_triangle(p, a, b, c);
}

}  // namespace meshdiff

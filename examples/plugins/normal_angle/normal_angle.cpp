// SPDX-License-Identifier: MIT
#include "normal_angle.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <meshdiff/parallel.h>

namespace normal_angle {

using meshdiff::Vec3;

std::vector<double> angles_deg(const std::vector<Vec3>& base_normals,
                               const meshdiff::TriangleMesh& other,
                               const std::vector<Vec3>& other_normals,
                               std::span<const meshdiff::ClosestPoint> pairs, int threads,
                               meshdiff::Progress& progress)
{
    std::vector<double> out(pairs.size());
    meshdiff::parallel_for(pairs.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const meshdiff::ClosestPoint& q = pairs[i];
            const Vec3& n = base_normals[i];
            if (q.face == meshdiff::no_face) {
                out[i] = std::numeric_limits<double>::quiet_NaN();
                continue;
            }
            const meshdiff::Face& f = other.faces[q.face];
            const Vec3 m = q.bary[0] * other_normals[f[0]] + q.bary[1] * other_normals[f[1]] +
                           q.bary[2] * other_normals[f[2]];
            // atan2(|n x m|, n . m): exact 0 for equal directions and accurate near 0 and 180
            // degrees, where acos of a rounded dot product is not.
            const double s = norm(cross(n, m));
            const double c = dot(n, m);
            out[i] = (norm(n) == 0 || norm(m) == 0) ? std::numeric_limits<double>::quiet_NaN()
                                                    : std::atan2(s, c) * (180 / std::numbers::pi);
        }
    });
    progress.check(1.0, "normal angle");
    return out;
}

}  // namespace normal_angle

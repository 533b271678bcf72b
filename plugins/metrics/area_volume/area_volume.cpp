// SPDX-License-Identifier: MIT
#include "area_volume.h"

#include <cmath>
#include <limits>

namespace meshdiff::area_volume {

Measures measure(const TriangleMesh& mesh)
{
    Measures m;
    Vec3 c{};
    for (const Vec3& p : mesh.positions) {
        c += p;
    }
    c = mesh.positions.empty() ? c : c / static_cast<double>(mesh.positions.size());
    // Long double sums: a million small terms of both signs keep ~1e-15 relative.
    long double area = 0, volume = 0, paper = 0;
    for (const Face& f : mesh.faces) {
        const Vec3 &a = mesh.positions[f[0]], &b = mesh.positions[f[1]], &d = mesh.positions[f[2]];
        const Vec3 n2 = cross(b - a, d - a);  // twice the area times the unit normal
        const double twice_area = norm(n2);
        area += 0.5 * twice_area;
        volume += dot(a, cross(b, d)) / 6.0;
        // (n·(X − C)) A / 3 with n A = n2 / 2.
        const Vec3 x = (a + b + d) / 3.0;
        paper += dot(n2, x - c) / 6.0;
    }
    m.area = static_cast<double>(area);
    m.volume = static_cast<double>(volume);
    m.volume_paper = static_cast<double>(paper);
    return m;
}

double change_pct(double base, double other)
{
    if (base == 0) {
        return other == 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    }
    return (other - base) / std::abs(base) * 100.0;
}

}  // namespace meshdiff::area_volume

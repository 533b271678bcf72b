// SPDX-License-Identifier: MIT
#include "meshdiff/render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "meshdiff/errors.h"

namespace meshdiff::render {

Aabb box_union(const Aabb& a, const Aabb& b)
{
    return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y), std::min(a.min.z, b.min.z)},
            {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y), std::max(a.max.z, b.max.z)}};
}

Camera fit_camera(const Aabb& box, double azimuth_deg, double elevation_deg, double aspect)
{
    if (!(aspect > 0) || !std::isfinite(aspect) || !std::isfinite(azimuth_deg) ||
        !std::isfinite(elevation_deg)) {
        throw InvalidInputError("camera: aspect must be > 0 and the view angles finite");
    }
    constexpr double deg = std::numbers::pi / 180;
    constexpr double fov_y = 30 * deg;
    const double az = azimuth_deg * deg;
    const double el = std::clamp(elevation_deg, -90.0, 90.0) * deg;
    Camera cam;
    cam.target = 0.5 * (box.min + box.max);
    double radius = 0.5 * box.diagonal();
    if (!(radius > 0)) {
        radius = 1;  // a point or an empty mesh: any finite view will do
    }
    const Vec3 dir{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    // Look-at basis: f towards the target; at the poles +y is parallel to f, so "up" becomes the
    // direction the azimuth turns away from (-z at az = 0), which keeps the picture continuous.
    const Vec3 f = -1.0 * dir;
    Vec3 up{0, 1, 0};
    if (std::abs(dir.y) > 0.999) {
        up = Vec3{-std::sin(az), 0, -std::cos(az)} * (dir.y > 0 ? 1.0 : -1.0);
    }
    const Vec3 s = normalized(cross(f, up));
    const Vec3 u = cross(s, f);
    // The closest eye distance at which all eight corners are inside both fields of view
    // (corner c at depth d = (c - target)·f needs dist >= |x|/tan(half fov) - d), plus a 5 %
    // margin: a tight fit for elongated meshes, where the bounding sphere would waste the frame.
    const double tan_y = std::tan(fov_y / 2), tan_x = tan_y * aspect;
    double dist = 0;
    for (int k = 0; k < 8; ++k) {
        const Vec3 c = Vec3{k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y,
                            k & 4 ? box.max.z : box.min.z} -
                       cam.target;
        const double d = dot(c, f);
        dist = std::max({dist, std::abs(dot(c, s)) / tan_x - d, std::abs(dot(c, u)) / tan_y - d});
    }
    dist = std::max(1.05 * dist, 1.2 * radius);
    cam.eye = cam.target + dist * dir;

    Mat4& v = cam.view;
    v = {};
    v[0] = float(s.x), v[4] = float(s.y), v[8] = float(s.z);
    v[1] = float(u.x), v[5] = float(u.y), v[9] = float(u.z);
    v[2] = float(-f.x), v[6] = float(-f.y), v[10] = float(-f.z);
    v[12] = float(-dot(s, cam.eye));
    v[13] = float(-dot(u, cam.eye));
    v[14] = float(dot(f, cam.eye));
    v[15] = 1;

    const double near_z = std::max(dist - 1.2 * radius, 1e-3 * radius);
    const double far_z = dist + 1.2 * radius;
    const double t = 1 / std::tan(fov_y / 2);
    Mat4& p = cam.projection;
    p = {};
    p[0] = float(t / aspect);
    p[5] = float(t);
    p[10] = float((far_z + near_z) / (near_z - far_z));
    p[11] = -1;
    p[14] = float(2 * far_z * near_z / (near_z - far_z));
    return cam;
}

Vec3 project_ndc(const Camera& camera, const Vec3& p)
{
    auto mul = [](const Mat4& m, const std::array<double, 4>& x) {
        std::array<double, 4> r{};
        for (int row = 0; row < 4; ++row) {
            for (int k = 0; k < 4; ++k) {
                r[row] += double(m[k * 4 + row]) * x[k];
            }
        }
        return r;
    };
    const auto e = mul(camera.view, {p.x, p.y, p.z, 1});
    const auto c = mul(camera.projection, e);
    return {c[0] / c[3], c[1] / c[3], c[2] / c[3]};
}

}  // namespace meshdiff::render

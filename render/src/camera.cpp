// SPDX-License-Identifier: MIT
#include "meshdiff/render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::render {

Aabb box_union(const Aabb& a, const Aabb& b)
{
    return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y), std::min(a.min.z, b.min.z)},
            {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y), std::max(a.max.z, b.max.z)}};
}

namespace {

//! The camera at the given angles that sees every point of `points` (a box's corners, or a
//! mesh's vertices) with a 5 % margin; `box` bounds them (near and far planes).
Camera fit_points(const std::vector<Vec3>& points, const Aabb& box, double azimuth_deg,
                  double elevation_deg, double aspect)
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
    // The target moves within the view plane to the middle of the points' projected extent,
    // so the picture is centred on what is drawn, not on the box.
    if (!points.empty()) {
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (const Vec3& p : points) {
            const Vec3 c = p - cam.target;
            x0 = std::min(x0, dot(c, s));
            x1 = std::max(x1, dot(c, s));
            y0 = std::min(y0, dot(c, u));
            y1 = std::max(y1, dot(c, u));
        }
        cam.target = cam.target + 0.5 * (x0 + x1) * s + 0.5 * (y0 + y1) * u;
    }
    // The closest eye distance at which every point is inside both fields of view (a point at
    // depth d = (p - target)·f needs dist >= |x|/tan(half fov) - d), plus a 5 % margin.
    const double tan_y = std::tan(fov_y / 2), tan_x = tan_y * aspect;
    double dist = 0;
    for (const Vec3& p : points) {
        const Vec3 c = p - cam.target;
        const double d = dot(c, f);
        dist = std::max({dist, std::abs(dot(c, s)) / tan_x - d, std::abs(dot(c, u)) / tan_y - d});
    }
    // Never inside the bounding sphere (the near plane needs room).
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

    // Depth planes from the box's bounding sphere about the (moved) target.
    const double reach = norm(cam.target - 0.5 * (box.min + box.max)) + 1.2 * radius;
    const double near_z = std::max(dist - reach, 1e-3 * radius);
    const double far_z = dist + reach;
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

std::vector<Vec3> corners(const Aabb& box)
{
    std::vector<Vec3> c;
    for (int k = 0; k < 8; ++k) {
        c.push_back({k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y,
                     k & 4 ? box.max.z : box.min.z});
    }
    return c;
}

}  // namespace

Camera fit_camera(const Aabb& box, double azimuth_deg, double elevation_deg, double aspect)
{
    return fit_points(corners(box), box, azimuth_deg, elevation_deg, aspect);
}

Camera fit_camera(const std::vector<const TriangleMesh*>& meshes, double azimuth_deg,
                  double elevation_deg, double aspect)
{
    // At most ~60k points in all: a stride through each mesh's vertices, plus its box corners
    // so that a stride can never miss an extreme by much on a coarse mesh.
    Aabb box{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    std::vector<Vec3> points;
    for (const TriangleMesh* m : meshes) {
        if (!m || m->positions.empty()) {
            continue;
        }
        const Aabb b = bounding_box(*m);
        box = box_union(box, b);
        const std::size_t stride = std::max<std::size_t>(1, m->positions.size() / 30000);
        for (std::size_t i = 0; i < m->positions.size(); i += stride) {
            points.push_back(m->positions[i]);
        }
    }
    if (points.empty()) {
        return fit_camera(Aabb{{-1, -1, -1}, {1, 1, 1}}, azimuth_deg, elevation_deg, aspect);
    }
    return fit_points(points, box, azimuth_deg, elevation_deg, aspect);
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

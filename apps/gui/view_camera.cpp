// SPDX-License-Identifier: MIT
#include "view_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "meshdiff/errors.h"

namespace meshdiff::gui {

namespace {
constexpr double deg = std::numbers::pi / 180;
constexpr double fov_y = 30 * deg;  // render::fit_camera's field of view
}  // namespace

ViewCamera orbit_camera(const Aabb& box, const Orbit& orbit, double aspect)
{
    if (!std::isfinite(orbit.zoom) || !(orbit.zoom > 0) || !std::isfinite(orbit.pan.x) ||
        !std::isfinite(orbit.pan.y) || !std::isfinite(orbit.pan.z)) {
        throw InvalidInputError("camera: zoom must be > 0 and the pan finite");
    }
    // The fitted eye distance comes from fit_camera, so zoom 1 and no pan is exactly the
    // picture `meshdiff render` makes of the same box.
    const render::Camera fitted = render::fit_camera(box, orbit.azimuth, orbit.elevation, aspect);
    const double fit_dist = norm(fitted.eye - fitted.target);
    double radius = 0.5 * box.diagonal();
    if (!(radius > 0)) {
        radius = 1;
    }
    const double az = orbit.azimuth * deg;
    const double el = std::clamp(orbit.elevation, -90.0, 90.0) * deg;
    const Vec3 dir{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    const Vec3 f = -1.0 * dir;
    Vec3 up{0, 1, 0};
    if (std::abs(dir.y) > 0.999) {
        up = Vec3{-std::sin(az), 0, -std::cos(az)} * (dir.y > 0 ? 1.0 : -1.0);
    }
    const Vec3 s = normalized(cross(f, up));
    const Vec3 u = cross(s, f);

    ViewCamera v;
    v.distance = fit_dist * orbit.zoom;
    v.right = s;
    v.up = u;
    v.forward = f;
    v.tan_half_y = std::tan(fov_y / 2);
    v.tan_half_x = v.tan_half_y * aspect;
    render::Camera& cam = v.camera;
    cam.target = fitted.target + orbit.pan;
    cam.eye = cam.target + v.distance * dir;
    render::Mat4& m = cam.view;
    m = {};
    m[0] = float(s.x), m[4] = float(s.y), m[8] = float(s.z);
    m[1] = float(u.x), m[5] = float(u.y), m[9] = float(u.z);
    m[2] = float(-f.x), m[6] = float(-f.y), m[10] = float(-f.z);
    m[12] = float(-dot(s, cam.eye));
    m[13] = float(-dot(u, cam.eye));
    m[14] = float(dot(f, cam.eye));
    m[15] = 1;
    // Near and far enclose the box wherever the pan moved the target; zoomed inside the box the
    // near plane stays a small positive fraction of the radius.
    const double reach = norm(cam.target - fitted.target) + 1.2 * radius;
    const double near_z = std::max(v.distance - reach, 1e-3 * radius * std::min(1.0, orbit.zoom));
    const double far_z = v.distance + reach;
    const double t = 1 / v.tan_half_y;
    render::Mat4& p = cam.projection;
    p = {};
    p[0] = float(t / aspect);
    p[5] = float(t);
    p[10] = float((far_z + near_z) / (near_z - far_z));
    p[11] = -1;
    p[14] = float(2 * far_z * near_z / (near_z - far_z));
    return v;
}

void orbit_drag(Orbit& orbit, double dx_pixels, double dy_pixels)
{
    orbit.azimuth = std::fmod(orbit.azimuth - 0.4 * dx_pixels, 360.0);
    orbit.elevation = std::clamp(orbit.elevation + 0.4 * dy_pixels, -89.0, 89.0);
}

void pan_drag(Orbit& orbit, const ViewCamera& view, double dx_pixels, double dy_pixels,
              int height_pixels)
{
    // World units per pixel at the target's depth.
    const double scale = 2 * view.distance * view.tan_half_y / std::max(1, height_pixels);
    orbit.pan = orbit.pan - (dx_pixels * scale) * view.right + (dy_pixels * scale) * view.up;
}

void zoom_wheel(Orbit& orbit, double steps)
{
    orbit.zoom = std::clamp(orbit.zoom * std::pow(0.9, steps), 1e-3, 1e2);
}

Ray pixel_ray(const ViewCamera& view, double px, double py, int width, int height)
{
    const double x = 2 * (px + 0.5) / std::max(1, width) - 1;
    const double y = 1 - 2 * (py + 0.5) / std::max(1, height);
    const Vec3 d =
        view.forward + (x * view.tan_half_x) * view.right + (y * view.tan_half_y) * view.up;
    return {view.camera.eye, normalized(d)};
}

std::optional<Pick> pick_vertex(const TriangleMesh& mesh, const Ray& ray, const Vec3& offset)
{
    // Möller & Trumbore (1997), two-sided; the origin moves instead of every vertex. The
    // barycentric test has a little slack so that a ray through an edge or a vertex, where
    // rounding could reject every neighbour, still hits one of them.
    constexpr double slack = 1e-9;
    const Vec3 o = ray.origin - offset;
    const Vec3& d = ray.direction;
    double best = std::numeric_limits<double>::infinity();
    std::optional<Pick> hit;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const Vec3& a = mesh.positions[mesh.faces[f][0]];
        const Vec3 e1 = mesh.positions[mesh.faces[f][1]] - a;
        const Vec3 e2 = mesh.positions[mesh.faces[f][2]] - a;
        const Vec3 p = cross(d, e2);
        const double det = dot(e1, p);
        if (std::abs(det) < 1e-300) {
            continue;
        }
        const double inv = 1 / det;
        const Vec3 s = o - a;
        const double bu = dot(s, p) * inv;
        if (bu < -slack || bu > 1 + slack) {
            continue;
        }
        const Vec3 q = cross(s, e1);
        const double bv = dot(d, q) * inv;
        if (bv < -slack || bu + bv > 1 + slack) {
            continue;
        }
        const double t = dot(e2, q) * inv;
        if (t > 0 && t < best) {
            best = t;
            Pick pk;
            pk.face = static_cast<std::uint32_t>(f);
            pk.t = t;
            pk.point = o + t * d;
            hit = pk;
        }
    }
    if (hit) {
        double nearest = std::numeric_limits<double>::infinity();
        for (std::uint32_t c : mesh.faces[hit->face]) {
            const double dist = norm(mesh.positions[c] - hit->point);
            if (dist < nearest) {
                nearest = dist;
                hit->vertex = c;
            }
        }
    }
    return hit;
}

}  // namespace meshdiff::gui

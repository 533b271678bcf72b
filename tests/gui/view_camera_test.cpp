// SPDX-License-Identifier: MIT
// The shared camera and the CPU picking: checked against render::fit_camera and project_ndc,
// and against a brute-force nearest-vertex search.
#include <cmath>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"
#include "view_camera.h"

namespace meshdiff::gui {
namespace {

TriangleMesh sphere()
{
    return shapes::icosphere(1.0, 3);
}

TEST(ViewCamera, ZoomOneIsTheFittedCamera)
{
    const Aabb box{{-1, -2, -0.5}, {3, 1, 0.5}};
    const Orbit o{.azimuth = 40, .elevation = 25};
    const ViewCamera v = orbit_camera(box, o, 1.5);
    const render::Camera f = render::fit_camera(box, 40, 25, 1.5);
    for (int i = 0; i < 16; ++i) {
        EXPECT_NEAR(v.camera.view[i], f.view[i], 1e-5) << i;
    }
    EXPECT_NEAR(norm(v.camera.eye - f.eye), 0, 1e-9);
    // The same point lands on the same pixel as in `meshdiff render`.
    const Vec3 p{0.5, 0.2, 0.1};
    const Vec3 a = render::project_ndc(v.camera, p), b = render::project_ndc(f, p);
    EXPECT_NEAR(a.x, b.x, 1e-5);
    EXPECT_NEAR(a.y, b.y, 1e-5);
}

TEST(ViewCamera, ZoomAndPanMoveTheEye)
{
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    Orbit o;
    const ViewCamera v1 = orbit_camera(box, o, 1);
    zoom_wheel(o, 1);
    const ViewCamera v2 = orbit_camera(box, o, 1);
    EXPECT_NEAR(v2.distance, 0.9 * v1.distance, 1e-12);
    // A pan of h pixels moves the target by the height the view spans at the target's depth.
    pan_drag(o, v2, 0, 100, 100);
    const ViewCamera v3 = orbit_camera(box, o, 1);
    EXPECT_NEAR(norm(v3.camera.target - v2.camera.target), 2 * v2.distance * v2.tan_half_y, 1e-9);
    EXPECT_NEAR(dot(v3.camera.target - v2.camera.target, v2.up), 2 * v2.distance * v2.tan_half_y,
                1e-9);
    // The target moved, so the point at the view centre is the new target.
    const Vec3 c = render::project_ndc(v3.camera, v3.camera.target);
    EXPECT_NEAR(c.x, 0, 1e-6);
    EXPECT_NEAR(c.y, 0, 1e-6);
    orbit_drag(o, 0, 1000);
    EXPECT_EQ(o.elevation, 89);
    o.zoom = 0;
    EXPECT_THROW(orbit_camera(box, o, 1), InvalidInputError);
}

TEST(ViewCamera, PixelRayGoesThroughTheProjectedPoint)
{
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    const ViewCamera v =
        orbit_camera(box, Orbit{.azimuth = 10, .elevation = 30, .zoom = 0.8}, 1.25);
    const Vec3 p{0.3, -0.4, 0.2};
    const Vec3 ndc = render::project_ndc(v.camera, p);
    const int w = 500, h = 400;
    const double px = (ndc.x + 1) / 2 * w - 0.5, py = (1 - ndc.y) / 2 * h - 0.5;
    const Ray r = pixel_ray(v, px, py, w, h);
    // Distance from p to the ray.
    const Vec3 d = p - r.origin;
    const Vec3 off = d - dot(d, r.direction) * r.direction;
    EXPECT_LT(norm(off), 1e-6);
}

TEST(ViewCamera, PickFindsTheFrontVertexUnderThePixel)
{
    const TriangleMesh m = sphere();
    const Aabb box = bounding_box(m);
    const Orbit o{.azimuth = 30, .elevation = 20};
    const int w = 640, h = 480;
    const ViewCamera v = orbit_camera(box, o, double(w) / h);
    int checked = 0;
    for (std::uint32_t i = 0; i < m.n_vertices(); i += 7) {
        const Vec3& p = m.positions[i];
        // Only vertices facing the eye are visible on a convex sphere.
        if (dot(p, normalized(v.camera.eye - p)) <= 0.3) {
            continue;
        }
        const Vec3 ndc = render::project_ndc(v.camera, p);
        const double px = (ndc.x + 1) / 2 * w - 0.5, py = (1 - ndc.y) / 2 * h - 0.5;
        const auto pick = pick_vertex(m, pixel_ray(v, px, py, w, h));
        ASSERT_TRUE(pick.has_value()) << i;
        EXPECT_EQ(pick->vertex, i);
        EXPECT_NEAR(norm(pick->point - p), 0, 1e-6);
        ++checked;
    }
    EXPECT_GT(checked, 10);
    // An offset mesh (the overlay's registration) is picked where it is drawn.
    const Vec3 shift{5, 0, 0};
    const Vec3 p = m.positions[0] + shift;
    const ViewCamera far = orbit_camera({box.min + shift, box.max + shift}, o, 1);
    const Vec3 ndc = render::project_ndc(far.camera, p);
    if (dot(m.positions[0], normalized(far.camera.eye - p)) > 0.3) {
        const auto pick = pick_vertex(
            m, pixel_ray(far, (ndc.x + 1) / 2 * 100 - 0.5, (1 - ndc.y) / 2 * 100 - 0.5, 100, 100),
            shift);
        ASSERT_TRUE(pick);
        EXPECT_EQ(pick->vertex, 0u);
    }
    // A ray that misses.
    EXPECT_FALSE(pick_vertex(m, Ray{{0, 5, 0}, {0, 1, 0}}).has_value());
}

}  // namespace
}  // namespace meshdiff::gui

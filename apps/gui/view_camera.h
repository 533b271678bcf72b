// SPDX-License-Identifier: MIT
// The shared camera of the three views (paper Figure 5: the windows are "manipulated in step"):
// orbit, pan and zoom about the fitted view of the comparison's bounding box, and CPU picking of
// the vertex under a pixel. No GL here.
#pragma once

#include <cstdint>
#include <optional>

#include "meshdiff/mesh.h"
#include "meshdiff/render/camera.h"

namespace meshdiff::gui {

//! \brief What the user changed: angles in degrees (render::fit_camera's convention), zoom as a
//! factor on the fitted eye distance (< 1 is closer), pan as a world-space shift of the target.
struct Orbit
{
    double azimuth = 30, elevation = 20;
    double zoom = 1;
    Vec3 pan{0, 0, 0};
};

//! \brief A camera with the basis and field of view picking needs.
struct ViewCamera
{
    render::Camera camera;
    Vec3 right, up, forward;  //!< unit vectors; forward points from the eye to the target
    double tan_half_x = 0, tan_half_y = 0;
    double distance = 0;  //!< eye to target, mesh units
};

//! \brief The camera for `orbit` on `box`: fit_camera's eye distance times zoom, looking at the
//! box centre plus pan, 30° vertical field of view.
//! \throw InvalidInputError when aspect is not positive or a value is not finite.
ViewCamera orbit_camera(const Aabb& box, const Orbit& orbit, double aspect);

//! Turns the orbit by a mouse drag: 0.4° per pixel, elevation clamped to ±89°.
void orbit_drag(Orbit& orbit, double dx_pixels, double dy_pixels);
//! Pans so that the point under the cursor follows it (at the target's depth).
void pan_drag(Orbit& orbit, const ViewCamera& view, double dx_pixels, double dy_pixels,
              int height_pixels);
//! Zooms by 0.9 per wheel step towards the target, zoom kept in [1e-3, 1e2].
void zoom_wheel(Orbit& orbit, double steps);

struct Ray
{
    Vec3 origin, direction;  //!< direction is a unit vector
};

//! The ray from the eye through the centre of pixel (px, py), y downwards, in a width × height
//! view.
Ray pixel_ray(const ViewCamera& view, double px, double py, int width, int height);

//! \brief The nearest triangle the ray hits (Möller–Trumbore on every face, drawn at
//! positions + offset) and its corner nearest to the hit point.
struct Pick
{
    std::uint32_t vertex = 0, face = 0;
    double t = 0;  //!< ray parameter of the hit, mesh units
    Vec3 point;    //!< the hit, in mesh coordinates (offset removed)
};
std::optional<Pick> pick_vertex(const TriangleMesh& mesh, const Ray& ray,
                                const Vec3& offset = {0, 0, 0});

}  // namespace meshdiff::gui

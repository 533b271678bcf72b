// SPDX-License-Identifier: MIT
// The fit-to-box camera: one camera per comparison, fitted to the union of both boxes, so the
// pictures of BASE and OTHER line up pixel for pixel.
#pragma once

#include <array>
#include <vector>

#include "meshdiff/mesh.h"

namespace meshdiff::render {

//! Column-major 4×4 matrix (OpenGL's layout), single precision as the shaders take it.
using Mat4 = std::array<float, 16>;

//! \brief A perspective camera looking at the centre of a box.
struct Camera
{
    Mat4 view{};        //!< world to eye (rigid: rotation + translation)
    Mat4 projection{};  //!< eye to clip
    Vec3 eye;           //!< camera position, world units
    Vec3 target;        //!< the point looked at (box centre)
};

//! The smallest box holding both.
Aabb box_union(const Aabb& a, const Aabb& b);

//! \brief Fits a camera so the whole box is inside the picture from any direction.
//!
//! Azimuth turns about the +y axis (0°: looking from +z towards −z, 90°: from +x), elevation lifts
//! the eye towards +y (90°: looking straight down). The eye is as close as it can be with all
//! eight corners of the box inside the view (30° vertical field of view, `aspect` = width /
//! height), less a 5 % margin.
//! \throw InvalidInputError when aspect is not positive or an angle is not finite.
Camera fit_camera(const Aabb& box, double azimuth_deg, double elevation_deg, double aspect);

//! \brief As above, but fitted to the meshes themselves (a stride of at most ~30k vertices of
//! each): centred on their projected extent, so a figure's meshes fill its panels instead of
//! their box's silhouette. One camera for all, so the pictures line up.
Camera fit_camera(const std::vector<const TriangleMesh*>& meshes, double azimuth_deg,
                  double elevation_deg, double aspect);

//! \return clip-space coordinates divided by w (x, y, z in [−1, 1] when visible).
Vec3 project_ndc(const Camera& camera, const Vec3& p);

}  // namespace meshdiff::render

// SPDX-License-Identifier: MIT
// mapping.overlay: both meshes in one view, each in its own colour, registered as in the paper
// (§4, "Side-By-Side Visualization and Overlay").
#pragma once

#include "meshdiff/mapping.h"

namespace meshdiff::overlay {

struct OverlaySettings
{
    Rgba base_color{0.29f, 0.565f, 0.851f, 1.0f};   //!< #4a90d9
    Rgba other_color{0.91f, 0.455f, 0.231f, 0.5f};  //!< #e8743b at alpha 0.5
};

//! \brief The geometric centre of a mesh: the mean of all its vertex positions (unreferenced
//! ones included, as in DESIGN §3's volume_paper). \throw InvalidInputError for no vertices.
Vec3 vertex_centre(const TriangleMesh& mesh);

//! \brief The paper's registration: "the geometric center of each mesh is calculated separately
//! and is translated to the origin", then both are drawn about that same point.
//! Output: `colors` = base_color for every vertex of input.mesh, `mesh_offset` =
//! −vertex_centre(input.mesh), `geometry` = *input.other translated by −vertex_centre(other)
//! (faces and normals kept) with other_color on every vertex, and a legend naming both meshes.
//! The field is not drawn (only its size is checked).
//! \throw InvalidInputError when input.other is missing or either mesh has no vertices.
MappingOutput overlay_meshes(const MappingInput& input, const OverlaySettings& settings);

}  // namespace meshdiff::overlay

// SPDX-License-Identifier: MIT
// The Open Inventor meaning of a parsed scene graph (state, Separator, transforms, coordinates,
// IndexedFaceSet), shared by reader.inventor and reader.vrml (VRML 1.0 is Inventor with another
// header), so neither plugin links the other.
#pragma once

#include <cstddef>

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "scene_parser.h"

namespace meshdiff::inventor {

struct InventorSettings
{
    //! Multiply coordinates by the transform state (Transform, Translation, Rotation, ...);
    //! false keeps the coordinates as written.
    bool apply_transforms = true;
};

//! \brief The mesh of an already parsed Inventor-style scene (Inventor or VRML 1.0), with the
//! semantics documented at read_inventor() (inventor_reader.h).
//! \param input_bytes the file size (bounds USE expansion).
//! \throw as read_inventor(), less the header errors.
TriangleMesh build_mesh(const scene::Scene& scene, std::size_t input_bytes,
                        const InventorSettings& settings = {},
                        Progress& progress = Progress::none());

}  // namespace meshdiff::inventor

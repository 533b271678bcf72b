// SPDX-License-Identifier: MIT
// The colormap mappings: pseudo-colouring of a per-vertex field (paper §4, "Pseudo-coloring").
#pragma once

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::colormaps {

//! \brief Per-vertex colours of `input.field` with the colour bar (range, ramp, legend).
//! Only `mesh` and `field` are read.
//! \throw InvalidInputError when the field is not one value per vertex of the mesh.
MappingOutput pseudo_color(const MappingInput& input, const mapping::ColormapSettings& settings);

}  // namespace meshdiff::colormaps

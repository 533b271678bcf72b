// SPDX-License-Identifier: MIT
// The unit vertex normals a mapping draws along (glyphs, perturbation bumps).
#pragma once

#include <string_view>
#include <vector>

#include "meshdiff/mapping.h"

namespace meshdiff {

//! \brief The input's vertex normals, normalised (a non-finite one becomes zero), or the mesh's
//! own when the input gives none. \throw InvalidInputError, naming the mapping `id`, when the
//! given normals are not one per vertex.
std::vector<Vec3> mapping_unit_normals(const MappingInput& input, std::string_view id);

}  // namespace meshdiff

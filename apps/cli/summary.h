// SPDX-License-Identifier: MIT
// MeshSummary (DESIGN §4): the counts and global measures `info` and reports print.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "meshdiff/mesh.h"

namespace meshdiff::cli {

//! \brief The MeshSummary of DESIGN §4 as far as core can compute it without metric plugins:
//! path, vertices, faces, source polygons, bounding box and its diagonal.
nlohmann::ordered_json mesh_summary(const TriangleMesh& mesh, const std::string& path);

//! Human-readable form of a summary, one "key: value" per line.
std::string format_summary(const nlohmann::ordered_json& summary);

} // namespace meshdiff::cli

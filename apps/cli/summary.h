// SPDX-License-Identifier: MIT
// MeshSummary (DESIGN §4): the counts and global measures `info` and reports print.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "meshdiff/mesh.h"
#include "meshdiff/registry.h"

namespace meshdiff::cli {

//! \brief The MeshSummary of DESIGN §4. Topology, area and volume come from the metric.topology
//! and metric.area_volume plugins when they are loaded (and are left out when not); counts,
//! bounding box and diagonal always come from core.
//! With `full` false only the core part is filled.
nlohmann::ordered_json mesh_summary(Registry& registry, const TriangleMesh& mesh,
                                    const std::string& path, bool full = true);

//! Human-readable form of a summary, one "key: value" per line.
std::string format_summary(const nlohmann::ordered_json& summary);

//! Sets `j` at a dotted path ("base_to_other.lower"), creating objects on the way.
void set_path(nlohmann::ordered_json& j, const std::string& path, const nlohmann::ordered_json& v);

//! A double as JSON: null for NaN and infinities (JSON has no such numbers).
nlohmann::ordered_json number(double v);

}  // namespace meshdiff::cli

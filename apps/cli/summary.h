// SPDX-License-Identifier: MIT
// MeshSummary (DESIGN §4): the counts and global measures `info` and reports print.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "meshdiff/mesh.h"
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "meshdiff/registry.h"

namespace meshdiff::cli {

//! \brief The MeshSummary of DESIGN §4. Topology, area and volume come from the metric.topology
//! and metric.area_volume plugins when they are loaded (and are left out when not); counts,
//! bounding box and diagonal always come from core.
//! With `full` false only the core part is filled.
//! `known`: per metric id, the scalars that metric already reported in this run, for both
//! meshes (keys "base.X" / "X.base" and "other.X" / "X.other"); the summary of the mesh that
//! `side` ("base" or "other") names takes its numbers from there instead of running the metric
//! again.
using KnownScalars = std::map<std::string, std::vector<std::pair<std::string, double>>>;
nlohmann::ordered_json mesh_summary(Registry& registry, const TriangleMesh& mesh,
                                    const std::string& path, bool full = true,
                                    const KnownScalars* known = nullptr,
                                    const std::string& side = "base");

//! Human-readable form of a summary, one "key: value" per line.
std::string format_summary(const nlohmann::ordered_json& summary);

//! Sets `j` at a dotted path ("base_to_other.lower"), creating objects on the way.
void set_path(nlohmann::ordered_json& j, const std::string& path, const nlohmann::ordered_json& v);

//! A double as JSON: null for NaN and infinities (JSON has no such numbers).
nlohmann::ordered_json number(double v);

}  // namespace meshdiff::cli

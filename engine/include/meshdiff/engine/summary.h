// SPDX-License-Identifier: MIT
// MeshSummary (DESIGN §4): the counts and global measures `info` and reports print, and the
// console digest of a report.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/registry.h"
#include "meshdiff/engine/report.h"

namespace meshdiff::engine {

//! Per metric id, the scalars that metric already reported in this run.
using KnownScalars = std::map<std::string, std::vector<std::pair<std::string, double>>>;

//! \brief The MeshSummary of DESIGN §4. Counts, bounding box and diagonal come from core; the
//! rest from every loaded metric that declares summary entries (MetricContributions::
//! mesh_summary; topology, area and volume today), taken from `known` when the run already
//! has them and otherwise by running the metric on the mesh against itself. With `full`
//! false only the core part is filled. `side` ("base" or "other") says which of the run's two
//! meshes this is, and so which of a known metric's scalars ("base.X" / "X.base") belong to it.
//! Each metric it runs is a stage of `progress` ("summary: Topology").
//! \throw what the metrics throw, tagged with their id.
MeshSummary mesh_summary(Registry& registry, const TriangleMesh& mesh, const std::string& path,
                         bool full = true, const KnownScalars* known = nullptr,
                         const std::string& side = "base", Progress& progress = Progress::none());

//! Human-readable form of a summary, one "key: value" per line.
std::string format_summary(const MeshSummary& summary);

//! \brief The console digest of a report's metrics: per metric, the lines it declared for the
//! summary (MetricContributions::summary), or every number when it declared none. One line per
//! Stats ("key: mean .. rms .. max .. p95 .. (n ..)") or number ("key: value").
std::string format_report(const Report& report);

//! A number as the tables and summaries print it ("%.4g" by default); "–" for none.
std::string format_value(const std::optional<double>& v, const char* format = "%.4g");

//! A length as a percentage of BASE's bounding-box diagonal, as Metro and MeshLab give it:
//! "1.63%"; empty when the diagonal is not a positive finite number.
std::string percent_of_diagonal(double length, double diagonal);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// The typed result of one comparison (DESIGN §4). It becomes the report's JSON only at the edge
// (to_json); the console summary, the CSV, the study's tables and the GUI read it directly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "meshdiff/geometry.h"
#include "meshdiff/metric_contributions.h"
#include "meshdiff/params.h"
#include "meshdiff/stats.h"

namespace meshdiff::engine {

//! One number of a MeshSummary that a metric declared (SummaryEntry).
struct SummaryValue
{
    std::string key;
    double value = 0;
    bool integer = false;
};

//! \brief The MeshSummary of DESIGN §4: counts and bounding box from core, topology, area and
//! volume from the metrics that declare summary entries.
struct MeshSummary
{
    std::string path;
    std::size_t vertices = 0, faces = 0;
    std::vector<SummaryValue> measures;  //!< counts first, then the rest, as declared
    Aabb box;
    std::size_t source_polygons = 0;
    std::vector<std::string> vertex_fields;
    bool has_normals = false, has_colors = false;

    std::optional<double> value(std::string_view key) const;
};

//! A proven enclosure [lower, upper] (the Hausdorff bounds).
struct Interval
{
    double lower = 0, upper = 0;
};

//! \brief What one metric reported for one direction.
struct MetricReport
{
    std::string id;   //!< the full id, "metric.NAME"
    std::string key;  //!< its object under "metrics": the short name
    std::vector<std::pair<std::string, Stats>> stats;     //!< report key -> Stats, field order
    std::vector<std::pair<std::string, double>> scalars;  //!< dotted path -> value
    std::vector<std::string> warnings;
    //! What the metric declared for the parameters it ran with (not part of the JSON; the
    //! study fills it again for reports read from its cache).
    MetricContributions declared;

    const Stats* find_stats(std::string_view report_key) const;
    //! A number by dotted path: "<stats key>.<mean|max|min|rms|stddev|median|p95|p99|
    //! area_weighted_mean|count|overflow|nonfinite>" or a scalar's path. Empty when the metric
    //! did not report it or the value is not finite (a Stats of no values has none).
    std::optional<double> value(std::string_view path) const;
    //! "<path>.lower" and "<path>.upper" as one interval, when both were reported.
    std::optional<Interval> interval(std::string_view path) const;
    //! Whether `path` names something the metric reported, finite or not: a Stats entry, one of
    //! its numbers, a scalar, or an interval (the paths MetricContributions may declare).
    bool reports(std::string_view path) const;
};

struct ReportSettings
{
    std::uint64_t seed = 0;
    int threads = 0;
    int bins = 64;
    double overflow_threshold = default_overflow_threshold;  //!< the run's MAX
    std::vector<std::string> stats_exclude;                  //!< vertex marks kept out of the Stats
    //! Vertices left out of the per-vertex Stats: of BASE (forward) and of OTHER (reverse).
    std::size_t stats_excluded_base = 0, stats_excluded_other = 0;
    std::vector<std::string> metrics;                           //!< ids, report order
    std::vector<std::pair<std::string, std::string>> versions;  //!< id -> version
    std::vector<std::pair<std::string, ParamValue>> params;     //!< "ID.key" -> effective value
};

struct Report
{
    std::string tool_version;
    MeshSummary base, other;
    ReportSettings settings;
    std::vector<MetricReport> metrics;  //!< BASE against OTHER
    std::vector<MetricReport> reverse;  //!< OTHER against BASE (--both-directions), else empty
    std::vector<std::pair<std::string, double>> timings;  //!< "load", "index", "<key>", ...

    //! The forward report of a metric by id or short name; null when it did not run.
    const MetricReport* metric(std::string_view id_or_key) const;
};

//! A double as JSON: null for NaN and infinities (JSON has no such numbers).
nlohmann::ordered_json number(double v);
nlohmann::ordered_json to_json(const Stats& stats);
nlohmann::ordered_json to_json(const MeshSummary& summary);
nlohmann::ordered_json to_json(const MetricReport& metric);
//! The report of DESIGN §4.
nlohmann::ordered_json to_json(const Report& report);

//! \brief Reads back what to_json wrote (the study's cache).
//! \throw InvalidInputError naming the first entry that is missing or of the wrong type.
Report report_from_json(const nlohmann::ordered_json& j);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// What a metric contributes beyond its report object: the numbers that the console summary, the
// study's tables, the GUI and the input summaries show, and what the engine needs to schedule
// it. Declared by the metric for its effective parameters, read by the engine; no front end
// names a metric.
#pragma once

#include <string>
#include <vector>

namespace meshdiff {

//! Which way a number improves (tables mark the best method of a column).
enum class Better { Lower, Higher, Neither };

//! \brief One number a metric contributes, found by a dotted path in its report object.
//!
//! The path names a Stats entry and one of its numbers ("field.mean", "difference.max";
//! a Stats entry alone, "field", means the whole Stats line of the console summary) or a scalar
//! ("symmetric.upper", "normals_opposite"). A path the metric did not report shows as empty.
struct MetricColumn
{
    std::string path;
    std::string label;  //!< column header or line label: "distance avg"
    std::string unit;   //!< "length", "%", "1/length^2", "" for a count or a pure number
    Better better = Better::Lower;
};

//! \brief A global quantity measured on both meshes, reported as the scalars "<key>.base",
//! "<key>.other" and "<key>.change_pct" (paper Table 2: area and volume with their change).
struct MetricMeasure
{
    std::string key;  //!< "area"
    std::string label;
    std::string unit;
};

//! \brief A number of one mesh that belongs in its MeshSummary (DESIGN §4). The metric reports
//! it for BASE as "base.<key>" or "<key>.base" and for OTHER as "other.<key>" or "<key>.other".
struct SummaryEntry
{
    std::string key;       //!< "genus", "area"
    bool integer = false;  //!< a count: printed and written without a fraction
};

//! \brief Everything a metric declares for one set of its parameters (Metric::contributions).
struct MetricContributions
{
    //! Lines of the console summary of `compare`, in order.
    std::vector<MetricColumn> summary;
    //! Columns of the study's per-method quality table (paper Tables 1 and 3).
    std::vector<MetricColumn> quality;
    //! Rows of the study's measure table (paper Table 2).
    std::vector<MetricMeasure> measures;
    //! The numbers panel of the GUI.
    std::vector<MetricColumn> gui;
    //! The error a study plots against face count and time, when the metric has one; the
    //! study plots the declared error of the lowest `plot_rank` among the metrics that ran.
    std::vector<MetricColumn> plot;
    int plot_rank = 100;
    //! Entries of the MeshSummary; a metric that declares them is run on a mesh against itself
    //! when a summary is wanted and the run did not already report them.
    std::vector<SummaryEntry> mesh_summary;
    //! Peak temporary memory beyond the shared comparison pairs, in bytes per face of BASE and
    //! OTHER together. The engine runs metrics in decreasing order of it (ties keep the
    //! registry's order), so that the largest temporaries never meet other metrics' cached data.
    double temporary_bytes_per_face = 0;
    //! Comparison::cached keys the metric reads; the engine releases a key once the last metric
    //! of the run that declares it has finished.
    std::vector<std::string> cached_keys;
    //! Per-vertex BASE fields (FieldSpec names) that a study draws as difference images, one
    //! range per group of methods (paper §4: the distance and the curvature differences).
    std::vector<std::string> figures;
    //! Whether an interactive front end runs the metric when the user named none: cheap and
    //! telling on first sight (metric.distance); the GUI's first comparison runs these.
    bool interactive_default = false;
    //! Whether a run that names no metric (`compare` without --metrics, a study without
    //! "metrics") includes it. False for a metric too slow to add to every run unasked
    //! (metric.msdm2); it still runs when named.
    bool run_by_default = true;
};

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// The comparison run behind `meshdiff compare`, the GUI and the study: the selected metric
// plugins over one shared Comparison, scheduled by what they declare, into a typed Report.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meshdiff/byte_sink.h"
#include "meshdiff/metric.h"
#include "meshdiff/registry.h"
#include "meshdiff/engine/report.h"

namespace meshdiff::engine {

struct CompareSettings
{
    std::string base, other;           //!< paths or URIs
    std::vector<std::string> metrics;  //!< ids or short names; empty = every metric plugin
    ParamOverrides overrides;
    bool both_directions = false;
    std::uint64_t seed = 0;
    int threads = 0;
    int bins = 64;
    //! The run's MAX (DESIGN §3, the paper's 3.4e10): values of larger magnitude are counted
    //! as overflowed by every Stats and make the differences they enter overflowed.
    double overflow_threshold = default_overflow_threshold;
    //! VertexMark bits (boundary 1, non-manifold 2) of the base mesh's vertices to keep out of
    //! every per-vertex Stats (`--stats-exclude`; 0, the paper's way, keeps all). The fields keep
    //! every value; the report gives how many vertices were left out.
    std::uint8_t stats_exclude = 0;
    //! Full MeshSummary of both inputs (topology, area, volume: two passes over each mesh); when
    //! false the inputs carry only path, counts and bounding box (nothing is written to read it).
    bool full_summaries = true;
    //! Keep a copy of OTHER in CompareOutput::other (the pictures of --images need it).
    bool keep_other = false;
    //! Keep every field in CompareOutput (for --csv, --fields, --images and the GUI); false
    //! frees each field once its statistics are taken, and the output's field lists stay empty.
    bool keep_fields = true;
};

//! Everything one run produced: the report and the per-vertex fields of BASE, in column order.
struct CompareOutput
{
    Report report;
    //! BASE as loaded, shared with the caller of compare_meshes (the GUI and the Python module
    //! keep it without a copy); never null after a run.
    std::shared_ptr<const TriangleMesh> base;
    TriangleMesh other;  //!< OTHER as loaded when settings.keep_other, else empty
    std::vector<ScalarField> vertex_fields;  //!< every per-vertex field, CSV column order
    //! The Stats of each of vertex_fields as the report has them (histogram included); empty
    //! for a field the metric gave no report key (flags).
    std::vector<std::optional<Stats>> vertex_stats;
    std::vector<ScalarField> face_fields;
};

//! \brief Loads both meshes, runs the metrics and builds the report.
//! \throw IOError, InvalidInputError, ParamError, Error (unknown metric), Cancelled
CompareOutput run_compare(Registry& registry, const CompareSettings& settings,
                          Progress& progress = Progress::none());

//! \brief The same on meshes already loaded; `s.base` and `s.other` only name them in the
//! report. `load_seconds` is reported as timings_s.load.
//! \pre both meshes pass check_mesh. \throw InvalidInputError, ParamError, Error, Cancelled
CompareOutput compare_meshes(Registry& registry, std::shared_ptr<const TriangleMesh> base,
                             const TriangleMesh& other, const CompareSettings& settings,
                             Progress& progress = Progress::none(), double load_seconds = 0);
//! The same on a BASE the run may keep (moved into CompareOutput::base).
inline CompareOutput compare_meshes(Registry& registry, TriangleMesh base,
                                    const TriangleMesh& other, const CompareSettings& settings,
                                    Progress& progress = Progress::none(), double load_seconds = 0)
{
    return compare_meshes(registry, std::make_shared<const TriangleMesh>(std::move(base)), other,
                          settings, progress, load_seconds);
}

//! Fills every MetricReport::declared of `report` from the loaded metrics, for their parameters
//! in `overrides` (reports read back from JSON carry no declarations). Metrics that are not
//! loaded keep none. \throw ParamError
void declare_contributions(Registry& registry, Report& report, const ParamOverrides& overrides);

//! The ids of the loaded metrics a run that names none runs (MetricContributions::run_by_default
//! for their parameters in `overrides`), in registry order.
//! \throw Error when there is none; ParamError
std::vector<std::string> default_metrics(Registry& registry, const ParamOverrides& overrides);
//! The ids of the loaded metrics that declare MetricContributions::interactive_default for
//! their parameters in `overrides`, in registry order: what an interactive front end runs when
//! the user named no metric. \throw ParamError
std::vector<std::string> interactive_default_metrics(Registry& registry,
                                                     const ParamOverrides& overrides);

//! The VertexMark bits named by `names` ("boundary", "non_manifold"); the names of `bits`.
//! \throw InvalidInputError naming an unknown name.
std::uint8_t stats_exclude_bits(const std::vector<std::string>& names);
std::vector<std::string> stats_exclude_names(std::uint8_t bits);

//! The CSV of DESIGN §4: `vertex,x,y,z,` then one column per field, 17 significant digits.
std::string fields_csv(const TriangleMesh& base, const std::vector<ScalarField>& fields);
//! The same text, passed to `out` in pieces of about 1 MiB (write_file_atomic streams it).
void write_fields_csv(ByteSink& out, const TriangleMesh& base,
                      const std::vector<ScalarField>& fields);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// `meshdiff study`: simplifiers × levels × metrics against reference meshes (paper §5), with
// the paper's tables, figures and one static page.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "meshdiff/params.h"
#include "meshdiff/progress.h"
#include "meshdiff/registry.h"
#include "meshdiff/engine/report.h"
#include "meshdiff/engine/simplify.h"

namespace meshdiff::engine {

//! One reference mesh of a study.
struct StudyDataset
{
    std::string name;    //!< row label, unique in the spec
    std::string source;  //!< resolved file path or gen: URI
};

//! One HMR method with its parameters; `params` keys are "ID.key" as on the command line.
struct StudyMethod
{
    std::string id;     //!< as written: full id or short name
    std::string label;  //!< column label, unique in the spec (default: the short name)
    ParamOverrides params;
};

//! One simplification target, the same for every method so that rows compare.
struct StudyLevel
{
    std::string label;  //!< "1000 faces", "ratio 0.25", "0.5%diag"
    TargetSpec target;
};

//! A mesh made elsewhere (an existing LOD series) compared as if a method had produced it.
struct StudyPrecomputed
{
    std::string dataset;  //!< name of a dataset of the spec
    std::string method;   //!< column label, e.g. "stanford"
    std::string level;    //!< row label, e.g. "res2"
    std::string source;   //!< resolved path
};

struct StudyImages
{
    bool enabled = true;
    int width = 640, height = 520;
    double azimuth = 30, elevation = 20;  //!< degrees
    std::string mapping = "rainbow";      //!< colormap of the difference images
    //! The range rule of every figure group (figure_range.h): `"range": "clip:99"` in the spec,
    //! or `--set MAPPING.range=RULE`; `ranges` holds rules for single fields or metrics
    //! (`"range": {"distance": "data", "gaussian_curvature": "clip:95"}`).
    std::string range = "clip:99";
    std::map<std::string, std::string> ranges;
};

//! \brief A parsed, validated study spec (SPEC.json).
struct StudySpec
{
    std::string name;
    std::string description;
    std::uint64_t seed = 0;
    //! The run's MAX for every comparison ("overflow_threshold", CompareSettings).
    double overflow_threshold = default_overflow_threshold;
    //! VertexMark bits kept out of the Stats ("stats_exclude": ["boundary", "non_manifold"]).
    std::uint8_t stats_exclude = 0;
    //! "reference": BASE is the reference mesh (error measured from every original vertex);
    //! "simplified": BASE is the method's output.
    std::string base = "reference";
    std::vector<StudyDataset> datasets;
    std::vector<StudyMethod> methods;
    std::vector<StudyLevel> levels;
    std::vector<std::string> metrics;  //!< empty = every metric plugin
    ParamOverrides metric_params;      //!< "ID.key" = value
    std::vector<StudyPrecomputed> precomputed;
    StudyImages images;
};

//! \brief Parses and validates a spec. Relative mesh paths are looked up next to the spec
//! file, then in `data_dir` (the spec's "data_dir", else MESHDIFF_DATA, else
//! `<spec folder>/../../shared/data`). Component ids and parameters are checked against the
//! registry. \throw InvalidInputError "SPEC.json: $.methods[2].id: no simplifier 'foo' ..." or
//! "SPEC.json:LINE:COL: ..." for malformed JSON.
StudySpec parse_study_spec(const std::string& text, const std::filesystem::path& spec_path,
                           const Registry& registry);

//! \brief One row of results.csv: one dataset, method and level.
struct StudyRow
{
    std::string dataset, method, method_id, level;
    nlohmann::ordered_json target;  //!< as in the simplify summary
    std::size_t faces = 0, vertices = 0;
    double time_s = 0;          //!< the simplifier's own time (0 for precomputed meshes)
    double reported_error = 0;  //!< the simplifier's own estimate, mesh units
    std::uint64_t compressed_bytes = 0;
    bool simplify_cached = false, compare_cached = false;
    bool reference_is_base = true;  //!< the report's BASE is the reference (StudySpec::base)
    std::vector<std::string> warnings;
    Report report;                      //!< the compare report (DESIGN §4)
    std::filesystem::path mesh_path;    //!< the simplified mesh in the cache
    std::filesystem::path fields_path;  //!< BASE with every per-vertex field (PLY) in the cache
    std::filesystem::path report_path;  //!< the compare report (JSON) in the cache
};

//! \brief One task of a study: one dataset x method x level (its simplification and its
//! comparison), or one precomputed mesh (its comparison). Points into the StudySpec it was
//! planned from, which must outlive it.
struct StudyTask
{
    std::size_t id = 0;  //!< index in plan_study's list: the row order of results.csv
    const StudyDataset* dataset = nullptr;
    const StudyMethod* method = nullptr;  //!< null for a precomputed mesh
    const StudyLevel* level = nullptr;    //!< null for a precomputed mesh
    const StudyPrecomputed* precomputed = nullptr;
    //! "isosurface / quadric / 15% of the faces"
    std::string label() const;
};

//! Every task of `spec`, dataset-major, then level, then method (spec order), then the
//! dataset's precomputed meshes: the rows of results.csv, numbered from 0.
std::vector<StudyTask> plan_study(const StudySpec& spec);

//! The content hash of a mesh's positions and faces (FNV-1a, hex) that keys the cache.
std::string mesh_content_hash(const TriangleMesh& mesh);

//! \brief Runs one task into the cache `out_dir/cache`, or reads it from there: the simplified
//! mesh and summary, then the comparison's report and fields, each file written whole under a
//! temporary name and renamed (tasks sharing a cache never see a part of a file).
//! `reference` is the task's dataset as loaded, `reference_hash` its mesh_content_hash.
//! \param cached_only read only: \throw Error naming the task when its results are missing.
//! \throw what simplifiers, metrics and IO throw, tagged.
StudyRow run_study_task(Registry& registry, const StudySpec& spec, const StudyTask& task,
                        const std::shared_ptr<const TriangleMesh>& reference,
                        const std::string& reference_hash, const std::filesystem::path& out_dir,
                        int threads, bool cached_only, Progress& progress = Progress::none());

//! The rows of one dataset and level: one table, one set of figures on one colour range.
struct StudyGroup
{
    std::string dataset, level;
    std::vector<const StudyRow*> rows;
};

//! Rows grouped by dataset and level, in the order they first appear.
std::vector<StudyGroup> study_groups(const std::vector<StudyRow>& rows);

struct StudyOutput
{
    std::vector<StudyRow> rows;  //!< dataset-major, then level, then method (spec order)
    std::vector<std::filesystem::path> files;  //!< every file written, relative to the out dir
};

//! \brief Runs every combination (in parallel across cores), caching simplified meshes and
//! comparisons under `out_dir/cache` by content hash and parameters, then writes results.csv,
//! tables.md, the figures and index.html. Progress lines ("study: 3/12 done, ~40 s left") go
//! to `log` unless `quiet`. \throw what simplifiers, metrics and IO throw, tagged.
//! `cached_only` (the gather of a Slurm run): every result must be in the cache already.
StudyOutput run_study(Registry& registry, const StudySpec& spec,
                      const std::filesystem::path& out_dir, int threads, bool quiet,
                      std::ostream& log, Progress& progress = Progress::none(),
                      bool cached_only = false);

//! results.csv: one row per StudyRow; columns dataset, method, method_id, level, faces, ...,
//! then every numeric leaf of report.metrics (histograms left out), 17 significant digits.
std::string study_csv(const std::vector<StudyRow>& rows);

//! tables.md: per dataset and level, Table 1/3 (the quality columns every metric declares, per
//! method) and Table 2 (the declared measures with their change in %), then error against face
//! count per method.
std::string study_tables_markdown(const StudySpec& spec, const std::vector<StudyRow>& rows);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
#include "compare.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <numeric>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/parallel.h"
#include "meshdiff/stats.h"
#include "meshdiff/version.h"
#include "summary.h"

namespace meshdiff::cli {

namespace fs = std::filesystem;

using json = nlohmann::ordered_json;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

json stats_json(const Stats& s)
{
    json j;
    j["count"] = s.count;
    j["min"] = number(s.min);
    j["max"] = number(s.max);
    j["mean"] = number(s.mean);
    j["rms"] = number(s.rms);
    j["stddev"] = number(s.stddev);
    j["median"] = number(s.median);
    j["p95"] = number(s.p95);
    j["p99"] = number(s.p99);
    j["area_weighted_mean"] = number(s.area_weighted_mean);
    j["overflow"] = s.overflow;
    j["nonfinite"] = s.nonfinite;
    json edges = json::array();
    for (double e : s.histogram.edges) {
        edges.push_back(number(e));
    }
    j["histogram"] = {{"edges", edges}, {"counts", s.histogram.counts}};
    return j;
}

std::vector<const ComponentInfo*> selected_metrics(const Registry& reg,
                                                   const std::vector<std::string>& names)
{
    std::vector<const ComponentInfo*> out;
    if (names.empty()) {
        out = reg.components(ComponentKind::Metric);
        if (out.empty()) {
            throw Error("no metric plugin is loaded");
        }
        return out;
    }
    for (const auto& n : names) {
        const ComponentInfo* info = &reg.find(ComponentKind::Metric, n);
        if (std::find(out.begin(), out.end(), info) == out.end()) {
            out.push_back(info);
        }
    }
    return out;
}

// Runs every metric on one direction; appends the fields of the forward direction to `out`
// and, when `scalars` is given, each metric's scalars under its id (for the input summaries).
json run_metrics(Registry& reg, const Comparison& cmp,
                 const std::vector<const ComponentInfo*>& metrics, const CompareSettings& s,
                 Progress& progress, json& timings, const std::string& timing_prefix,
                 CompareOutput* out, KnownScalars* scalars)
{
    json result = json::object();
    // One metric after another, each parallel inside: running them at the same time was
    // measured no faster on a 1M-face pair (1.75-2.14 s against 1.51-1.80 s) and held the
    // temporaries of two metrics at once (212 MB peak against 181 MB).
    struct Run
    {
        MetricResult result;
        std::vector<Stats> stats;  //!< per field (empty Stats where the report key is "")
        double seconds = 0;
    };
    std::vector<Run> runs(metrics.size());
    const std::vector<double>& areas = cmp.base_vertex_areas();
    const std::vector<double> no_weights;
    const bool keep_fields = out != nullptr && s.keep_fields;
    // metric.hausdorff runs first: its temporaries are the largest of any metric (~55 bytes per
    // triangle), and the curvature metrics leave their shared neighbourhoods in the Comparison's
    // cache until the end of the run; in that order the two never add up (peak 154 MB instead of
    // 183 MB on a 1M + 100k pair). The report keeps the registry's order.
    std::vector<std::size_t> run_order(metrics.size());
    std::iota(run_order.begin(), run_order.end(), std::size_t{0});
    std::stable_partition(run_order.begin(), run_order.end(),
                          [&](std::size_t i) { return metrics[i]->id == "metric.hausdorff"; });
    for (const std::size_t i : run_order) {
        const ComponentInfo& info = *metrics[i];
        const auto t0 = std::chrono::steady_clock::now();
        const ParamSet params = Registry::params_for(info, s.overrides);
        MetricResult& r = runs[i].result;
        r = Registry::invoke(info, [&] { return reg.metric(info).compute(cmp, params, progress); });
        runs[i].seconds = seconds_since(t0);
        for (const auto& f : r.fields) {
            const std::size_t expected = f.field.location == Location::Vertex
                                             ? cmp.base().n_vertices()
                                             : cmp.base().n_faces();
            if (f.field.values.size() != expected) {
                throw Error(info.id + ": field '" + f.field.name + "' has " +
                            std::to_string(f.field.values.size()) + " values for " +
                            std::to_string(expected) + " elements");
            }
        }
        // Summarised as soon as the metric is done, one task per field (each a few selections
        // over a million values), so that fields nobody exports are freed before the next
        // metric runs.
        runs[i].stats.resize(r.fields.size());
        parallel_for(
            r.fields.size(), s.threads,
            [&](std::size_t b, std::size_t e) {
                for (std::size_t k = b; k < e; ++k) {
                    auto& f = r.fields[k];
                    const auto& weights = f.field.location == Location::Vertex ? areas : no_weights;
                    if (!f.report_key.empty()) {
                        // A field nobody exports lends its storage to its own statistics.
                        runs[i].stats[k] = keep_fields
                                               ? summarize(f.field.values, weights,
                                                           default_overflow_threshold, s.bins)
                                               : summarize(std::move(f.field.values), weights,
                                                           default_overflow_threshold, s.bins);
                    }
                    if (!keep_fields) {
                        std::vector<double>().swap(f.field.values);
                    }
                }
            },
            1);
    }
    for (std::size_t m = 0; m < metrics.size(); ++m) {
        const ComponentInfo* info = metrics[m];
        MetricResult& r = runs[m].result;
        timings[timing_prefix + std::string(info->short_name())] = runs[m].seconds;
        if (scalars) {
            (*scalars)[info->id] = r.scalars;
        }
        json obj = json::object();
        for (std::size_t i = 0; i < r.fields.size(); ++i) {
            auto& f = r.fields[i];
            if (!f.report_key.empty()) {
                obj[f.report_key] = stats_json(runs[m].stats[i]);
            }
            if (keep_fields) {
                (f.field.location == Location::Vertex ? out->vertex_fields : out->face_fields)
                    .push_back(std::move(f.field));
            }
        }
        for (const auto& [path, value] : r.scalars) {
            set_path(obj, path, number(value));
        }
        if (!r.warnings.empty()) {
            obj["warnings"] = r.warnings;
        }
        result[std::string(info->short_name())] = obj;
    }
    return result;
}

}  // namespace

CompareOutput run_compare(Registry& reg, const CompareSettings& s, Progress& progress)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (s.prefault) {
        // The meshes, pairs and fields of a run take about 2-3 times the input files' bytes
        // (the 28 MB 1M/100k PLY pair: 71 MB of heap at the peak of a distance run, measured
        // with heaptrack), most of it filled on one thread.
        std::uintmax_t bytes = 0;
        for (const std::string& path : {s.base, s.other}) {
            std::error_code ec;
            const std::uintmax_t size = fs::file_size(path, ec);
            bytes += ec ? 0 : size;
        }
        prefault_heap(static_cast<std::size_t>(std::min<std::uintmax_t>(2 * bytes, 1ull << 32)),
                      s.threads);
    }
    TriangleMesh base = load_mesh(reg, s.base, s.overrides, progress, s.threads);
    const TriangleMesh other = load_mesh(reg, s.other, s.overrides, progress, s.threads);
    return compare_meshes(reg, std::move(base), other, s, progress, seconds_since(t0));
}

CompareOutput compare_meshes(Registry& reg, TriangleMesh base, const TriangleMesh& other,
                             const CompareSettings& s, Progress& progress, double load_seconds)
{
    const auto metrics = selected_metrics(reg, s.metrics);
    CompareOutput out;
    json timings = json::object();
    timings["load"] = load_seconds;
    out.base = std::move(base);
    if (s.keep_other) {
        out.other = other;
    }

    const Comparison cmp(out.base, other, s.seed, s.threads);
    // The shared work, done once and timed on its own: both indices and the comparison pairs.
    auto t0 = std::chrono::steady_clock::now();
    cmp.pairs(NormalCheck::Count, progress);
    if (s.both_directions) {
        cmp.reversed().pairs(NormalCheck::Count, progress);
    }
    timings["index"] = seconds_since(t0);

    // The metrics first: the input summaries reuse what metric.topology and metric.area_volume
    // reported for both meshes instead of running them again.
    KnownScalars known;
    json metrics_json = run_metrics(reg, cmp, metrics, s, progress, timings, "", &out, &known);
    if (s.both_directions) {
        metrics_json["reverse"] = run_metrics(reg, cmp.reversed(), metrics, s, progress, timings,
                                              "reverse.", nullptr, nullptr);
    }
    json report;
    report["tool"] = {{"name", "meshdiff"}, {"version", std::string(version())}};
    report["inputs"] = {
        {"base", mesh_summary(reg, out.base, s.base, s.full_summaries, &known, "base")},
        {"other", mesh_summary(reg, other, s.other, s.full_summaries, &known, "other")}};
    json settings;
    settings["seed"] = s.seed;
    settings["threads"] = s.threads;
    settings["bins"] = s.bins;
    json ids = json::array();
    json params = json::object();
    json versions = json::object();
    for (const ComponentInfo* info : metrics) {
        ids.push_back(info->id);
        versions[info->id] = info->version;
        for (const auto& [k, v] : Registry::params_for(*info, s.overrides).values()) {
            std::visit([&](const auto& x) { params[info->id + "." + k] = x; }, v);
        }
    }
    settings["metrics"] = ids;
    settings["versions"] = versions;
    settings["params"] = params;
    report["settings"] = settings;
    report["metrics"] = std::move(metrics_json);
    report["timings_s"] = timings;
    out.report = std::move(report);
    return out;
}

std::string fields_csv(const TriangleMesh& base, const std::vector<ScalarField>& fields)
{
    std::string csv = "vertex,x,y,z";
    for (const auto& f : fields) {
        csv += "," + f.name;
    }
    csv += "\n";
    csv.reserve(base.n_vertices() * (4 + fields.size()) * 24);
    char buf[64];
    auto put = [&](double v) {
        const int n = std::snprintf(buf, sizeof buf, ",%.17g", v);
        csv.append(buf, static_cast<std::size_t>(n));
    };
    for (std::size_t v = 0; v < base.n_vertices(); ++v) {
        csv += std::to_string(v);
        put(base.positions[v].x);
        put(base.positions[v].y);
        put(base.positions[v].z);
        for (const auto& f : fields) {
            put(f.values[v]);
        }
        csv += "\n";
    }
    return csv;
}

namespace {

void flatten(const json& j, const std::string& prefix, std::string& out)
{
    char buf[64];
    auto num = [&](const json& v) {
        if (v.is_null()) {
            return std::string("n/a");
        }
        if (v.is_number_integer() || v.is_number_unsigned()) {
            return v.dump();
        }
        std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
        return std::string(buf);
    };
    if (j.is_object() && j.contains("histogram")) {
        out += prefix + ": mean " + num(j["mean"]) + "  rms " + num(j["rms"]) + "  max " +
               num(j["max"]) + "  p95 " + num(j["p95"]) + "  (n " + num(j["count"]);
        if (j["overflow"].get<std::size_t>() > 0) {
            out += ", overflow " + num(j["overflow"]);
        }
        if (j["nonfinite"].get<std::size_t>() > 0) {
            out += ", undefined " + num(j["nonfinite"]);
        }
        out += ")\n";
        return;
    }
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            flatten(v, prefix.empty() ? k : prefix + "." + k, out);
        }
        return;
    }
    if (j.is_array()) {
        out += prefix + ": " + j.dump() + "\n";
        return;
    }
    out += prefix + ": " + (j.is_string() ? j.get<std::string>() : num(j)) + "\n";
}

}  // namespace

std::string format_report(const json& report)
{
    std::string out;
    flatten(report["metrics"], "", out);
    return out;
}

}  // namespace meshdiff::cli

// SPDX-License-Identifier: MIT
#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/memory_estimate.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <numeric>

#include <sys/resource.h>

#include "meshdiff/errors.h"
#include "meshdiff/log.h"
#include "meshdiff/limits.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/parallel.h"
#include "meshdiff/stats.h"
#include "meshdiff/version.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/metric.h"

namespace meshdiff::engine {

namespace {

// Where a large run peaks, at debug: the process's high-water mark after each stage.
void log_peak_memory(const std::string& stage)
{
    if (log_enabled(LogLevel::Debug)) {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        log_message(LogLevel::Debug, "compare: after " + stage + ": peak resident " +
                                         std::to_string(usage.ru_maxrss / 1024) + " MB");
    }
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<const ComponentInfo*> selected_metrics(const Registry& reg,
                                                   const std::vector<std::string>& names)
{
    std::vector<const ComponentInfo*> out;
    for (const auto& n : names) {
        const ComponentInfo* info = &reg.find(ComponentKind::Metric, n);
        if (std::find(out.begin(), out.end(), info) == out.end()) {
            out.push_back(info);
        }
    }
    return out;
}

//! One selected metric with its effective parameters and what it declared for them.
struct Planned
{
    const ComponentInfo* info;
    ParamSet params;
    MetricContributions declared;
};

std::vector<Planned> plan_metrics(Registry& reg, const std::vector<const ComponentInfo*>& metrics,
                                  const ParamOverrides& overrides)
{
    std::vector<Planned> out;
    for (const ComponentInfo* info : metrics) {
        ParamSet params = Registry::params_for(*info, overrides);
        MetricContributions declared =
            Registry::invoke(*info, [&] { return reg.metric(*info).contributions(params); });
        out.push_back({info, std::move(params), std::move(declared)});
    }
    return out;
}

// Runs every metric on one direction into `reports` (registry order); appends the fields of the
// forward direction to `out` and, when `scalars` is given, each metric's scalars under its id
// (for the input summaries).
void run_metrics(Registry& reg, const Comparison& cmp, const std::vector<Planned>& plan,
                 const CompareSettings& s, Progress& progress, Report& report, bool reverse,
                 bool release_cached, CompareOutput* out, KnownScalars* scalars)
{
    // One metric after another, each parallel inside: running them at the same time was
    // measured no faster on a 1M-face pair (1.75-2.14 s against 1.51-1.80 s) and held the
    // temporaries of two metrics at once (212 MB peak against 181 MB).
    std::vector<MetricReport>& reports = reverse ? report.reverse : report.metrics;
    reports.assign(plan.size(), {});
    std::vector<MetricResult> results(plan.size());
    std::vector<double> seconds(plan.size(), 0.0);
    const std::vector<double>& areas = cmp.base_vertex_areas();
    const std::vector<double> no_weights;
    // The vertices kept out of the Stats (--stats-exclude), from core's marks of BASE.
    std::vector<std::uint8_t> excluded;
    if (s.stats_exclude != 0) {
        const auto marks = shared_adjacency(cmp, cmp.base())->vertex_marks();
        excluded.resize(marks.size());
        std::size_t n = 0;
        for (std::size_t v = 0; v < marks.size(); ++v) {
            excluded[v] = (marks[v] & s.stats_exclude) != 0;
            n += excluded[v];
        }
        (reverse ? report.settings.stats_excluded_other : report.settings.stats_excluded_base) = n;
    }
    // The values and weights of the kept vertices, for a per-vertex field with exclusions.
    const auto kept = [&](const std::vector<double>& values, const std::vector<double>& weights) {
        std::pair<std::vector<double>, std::vector<double>> out;
        for (std::size_t v = 0; v < values.size(); ++v) {
            if (!excluded[v]) {
                out.first.push_back(values[v]);
                if (!weights.empty()) {
                    out.second.push_back(weights[v]);
                }
            }
        }
        return out;
    };
    const bool keep_fields = out != nullptr && s.keep_fields;
    // The metric with the largest declared temporaries runs first (hausdorff's ~55 bytes per
    // face), before any metric leaves shared data in the Comparison's cache: in that order the
    // two never add up (peak 154 MB instead of 183 MB on a 1M + 100k pair). A cached key is
    // released once the last metric that declares it is done (in the last direction of the
    // run: cached data is per mesh and serves both). The report keeps the registry's order.
    std::vector<std::size_t> run_order(plan.size());
    std::iota(run_order.begin(), run_order.end(), std::size_t{0});
    std::stable_sort(run_order.begin(), run_order.end(), [&](std::size_t a, std::size_t b) {
        return plan[a].declared.temporary_bytes_per_face >
               plan[b].declared.temporary_bytes_per_face;
    });
    std::map<std::string, std::size_t> last_user;  // cached key -> position in run_order
    for (std::size_t k = 0; k < run_order.size(); ++k) {
        for (const std::string& key : plan[run_order[k]].declared.cached_keys) {
            last_user[key] = k;
        }
    }
    for (std::size_t k = 0; k < run_order.size(); ++k) {
        const std::size_t i = run_order[k];
        const ComponentInfo& info = *plan[i].info;
        const auto t0 = std::chrono::steady_clock::now();
        MetricResult& r = results[i];
        // The metric's own stages nest inside this one; a progress display shows it whenever
        // none of them is running.
        const std::string stage = (reverse ? "reverse: " : "") + info.display_name;
        progress.check(0.0, stage);
        r = Registry::invoke(
            info, [&] { return reg.metric(info).compute(cmp, plan[i].params, progress); });
        seconds[i] = seconds_since(t0);
        for (const auto& [key, last] : last_user) {
            if (release_cached && last == k) {
                cmp.release(key);
            }
        }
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
        std::vector<Stats> stats(r.fields.size());
        parallel_for(
            r.fields.size(), s.threads,
            [&](std::size_t b, std::size_t e) {
                for (std::size_t f = b; f < e; ++f) {
                    auto& field = r.fields[f];
                    const auto& weights =
                        field.field.location == Location::Vertex ? areas : no_weights;
                    if (!field.report_key.empty() && !excluded.empty() &&
                        field.field.location == Location::Vertex) {
                        auto [values, w] = kept(field.field.values, weights);
                        stats[f] = summarize(std::move(values), w, s.overflow_threshold, s.bins);
                    } else if (!field.report_key.empty()) {
                        // A field nobody exports lends its storage to its own statistics.
                        stats[f] = keep_fields ? summarize(field.field.values, weights,
                                                           s.overflow_threshold, s.bins)
                                               : summarize(std::move(field.field.values), weights,
                                                           s.overflow_threshold, s.bins);
                    }
                    if (!keep_fields) {
                        std::vector<double>().swap(field.field.values);
                    }
                }
            },
            1);
        MetricReport& m = reports[i];
        m.id = info.id;
        m.key = std::string(info.short_name());
        m.declared = plan[i].declared;
        for (std::size_t f = 0; f < r.fields.size(); ++f) {
            if (!r.fields[f].report_key.empty()) {
                m.stats.emplace_back(r.fields[f].report_key, std::move(stats[f]));
            }
        }
        m.scalars = r.scalars;
        m.warnings = std::move(r.warnings);
        log_peak_memory(stage);
        progress.check(1.0, stage);  // with its statistics, which take a while at 50M
    }
    for (std::size_t i = 0; i < plan.size(); ++i) {
        report.timings.emplace_back((reverse ? "reverse." : "") + reports[i].key, seconds[i]);
        if (scalars) {
            (*scalars)[plan[i].info->id] = std::move(results[i].scalars);
        }
        if (keep_fields) {
            for (auto& f : results[i].fields) {
                if (f.field.location == Location::Vertex) {
                    const Stats* stats =
                        f.report_key.empty() ? nullptr : reports[i].find_stats(f.report_key);
                    out->vertex_stats.push_back(stats ? std::optional(*stats) : std::nullopt);
                    out->vertex_fields.push_back(std::move(f.field));
                } else {
                    out->face_fields.push_back(std::move(f.field));
                }
            }
        }
    }
}

}  // namespace

CompareOutput run_compare(Registry& reg, const CompareSettings& s, Progress& progress)
{
    checked_threads(s.threads);  // before the minutes of loading, not inside the first loop
    const auto t0 = std::chrono::steady_clock::now();
    // The memory estimate first, from the counts the files' headers give: a run that cannot fit
    // stops before minutes of loading, with the estimate, instead of being killed later.
    const std::vector<std::string> ids =
        s.metrics.empty() ? default_metrics(reg, s.overrides) : s.metrics;
    MeshCounts base_counts = peek_mesh_counts(reg, s.base, s.overrides);
    const MeshCounts other_counts = peek_mesh_counts(reg, s.other, s.overrides);
    check_memory(
        estimate_compare(reg, base_counts, other_counts, ids, s.both_directions, s.keep_fields));
    TriangleMesh base = load_mesh(reg, s.base, s.overrides, progress, s.threads);
    if (!base_counts.exact) {
        // Counted from the file size: again with BASE's own count, before OTHER is loaded.
        base_counts = {double(base.n_vertices()), double(base.n_faces()), true};
        check_memory(estimate_compare(reg, base_counts, other_counts, ids, s.both_directions,
                                      s.keep_fields));
    }
    const TriangleMesh other = load_mesh(reg, s.other, s.overrides, progress, s.threads);
    // The metrics resolved once, for the estimate and the run.
    CompareSettings resolved = s;
    resolved.metrics = ids;
    return compare_meshes(reg, std::make_shared<const TriangleMesh>(std::move(base)), other,
                          resolved, progress, seconds_since(t0));
}

CompareOutput compare_meshes(Registry& reg, std::shared_ptr<const TriangleMesh> base,
                             const TriangleMesh& other, const CompareSettings& s,
                             Progress& progress, double load_seconds)
{
    if (!base) {
        throw Error("compare_meshes: no BASE mesh");
    }
    // Meshes built in memory (GUI, Python) skip load_mesh: the supported range and the indices
    // are checked here too, before the spatial index that overflowed on 1e39 is built.
    check_mesh(*base, s.base.empty() ? "BASE" : s.base);
    check_mesh(other, s.other.empty() ? "OTHER" : s.other);
    const std::vector<Planned> plan = plan_metrics(
        reg,
        selected_metrics(reg, s.metrics.empty() ? default_metrics(reg, s.overrides) : s.metrics),
        s.overrides);
    CompareOutput out;
    Report& report = out.report;
    report.tool_version = std::string(version());
    report.timings.emplace_back("load", load_seconds);
    out.base = std::move(base);
    if (s.keep_other) {
        out.other = other;
    }

    const Comparison cmp(*out.base, other, s.seed, s.threads, s.overflow_threshold);
    // The shared work of a direction, done once and timed on its own: the index of its OTHER
    // and the comparison pairs.
    auto t0 = std::chrono::steady_clock::now();
    cmp.pairs(NormalCheck::Count, progress);
    report.timings.emplace_back("index", seconds_since(t0));
    log_peak_memory("index");

    // The metrics first: the input summaries reuse what the summary metrics reported for both
    // meshes instead of running them again.
    KnownScalars known;
    run_metrics(reg, cmp, plan, s, progress, report, false, !s.both_directions, &out, &known);
    if (s.both_directions) {
        // BASE's pairs are done with before BASE's index is built for the reverse: at no time
        // are both held (at 50M triangles, 1.2 GB of pairs and areas, and 1.5 GB of index).
        cmp.release_base_pairs();
        t0 = std::chrono::steady_clock::now();
        cmp.reversed().pairs(NormalCheck::Count, progress);
        report.timings.emplace_back("reverse.index", seconds_since(t0));
        log_peak_memory("reverse: index");
        run_metrics(reg, cmp.reversed(), plan, s, progress, report, true, true, nullptr, nullptr);
    }
    report.base = mesh_summary(reg, *out.base, s.base, s.full_summaries, &known, "base");
    report.other = mesh_summary(reg, other, s.other, s.full_summaries, &known, "other");
    ReportSettings& settings = report.settings;
    settings.seed = s.seed;
    settings.threads = s.threads;
    settings.bins = s.bins;
    settings.overflow_threshold = s.overflow_threshold;
    settings.stats_exclude = stats_exclude_names(s.stats_exclude);
    for (const Planned& p : plan) {
        settings.metrics.push_back(p.info->id);
        settings.versions.emplace_back(p.info->id, p.info->version);
        for (const auto& [k, v] : p.params.values()) {
            settings.params.emplace_back(p.info->id + "." + k, v);
        }
    }
    return out;
}

void declare_contributions(Registry& reg, Report& report, const ParamOverrides& overrides)
{
    for (auto* list : {&report.metrics, &report.reverse}) {
        for (MetricReport& m : *list) {
            if (const ComponentInfo* info = reg.try_find(ComponentKind::Metric, m.id)) {
                m.declared = plan_metrics(reg, {info}, overrides).front().declared;
            }
        }
    }
}

std::vector<std::string> default_metrics(Registry& reg, const ParamOverrides& overrides)
{
    std::vector<std::string> out;
    for (const Planned& p : plan_metrics(reg, reg.components(ComponentKind::Metric), overrides)) {
        if (p.declared.run_by_default) {
            out.push_back(p.info->id);
        }
    }
    if (out.empty()) {
        throw Error(reg.components(ComponentKind::Metric).empty()
                        ? "no metric plugin is loaded"
                        : "every loaded metric runs only when named (give --metrics)");
    }
    return out;
}

std::vector<std::string> interactive_default_metrics(Registry& reg, const ParamOverrides& overrides)
{
    std::vector<std::string> out;
    for (const Planned& p : plan_metrics(reg, reg.components(ComponentKind::Metric), overrides)) {
        if (p.declared.interactive_default) {
            out.push_back(p.info->id);
        }
    }
    return out;
}

std::uint8_t stats_exclude_bits(const std::vector<std::string>& names)
{
    std::uint8_t bits = 0;
    for (const std::string& n : names) {
        if (n == "boundary") {
            bits |= static_cast<std::uint8_t>(VertexMark::Boundary);
        } else if (n == "non_manifold") {
            bits |= static_cast<std::uint8_t>(VertexMark::NonManifold);
        } else {
            throw InvalidInputError("stats exclude: '" + n +
                                    "' is not one of boundary, non_manifold");
        }
    }
    return bits;
}

std::vector<std::string> stats_exclude_names(std::uint8_t bits)
{
    std::vector<std::string> out;
    if (bits & static_cast<std::uint8_t>(VertexMark::Boundary)) {
        out.push_back("boundary");
    }
    if (bits & static_cast<std::uint8_t>(VertexMark::NonManifold)) {
        out.push_back("non_manifold");
    }
    return out;
}

void write_fields_csv(ByteSink& out, const TriangleMesh& base,
                      const std::vector<ScalarField>& fields)
{
    std::string csv = "vertex,x,y,z";
    for (const auto& f : fields) {
        csv += "," + f.name;
    }
    csv += "\n";
    // In pieces of about 1 MiB: the file is never whole in memory.
    constexpr std::size_t piece = std::size_t{1} << 20;
    csv.reserve(piece + 4096);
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
        if (csv.size() >= piece) {
            out.append(csv);
            csv.clear();
        }
    }
    out.append(csv);
}

std::string fields_csv(const TriangleMesh& base, const std::vector<ScalarField>& fields)
{
    StringSink out;
    write_fields_csv(out, base, fields);
    return std::move(out.text);
}

}  // namespace meshdiff::engine

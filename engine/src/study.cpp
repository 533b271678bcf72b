// SPDX-License-Identifier: MIT
#include "meshdiff/engine/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/output_files.h"
#include "meshdiff/parallel.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/version.h"
#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/engine/plot.h"
#include "meshdiff/engine/study_images.h"
#include "content_hash.h"
#include "study_outputs.h"

namespace meshdiff::engine {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// ---- cache keys ---------------------------------------------------------------------------

void hash_mesh(Hasher& h, const TriangleMesh& m)
{
    h.bytes(m.positions.data(), m.positions.size() * sizeof(Vec3));
    h.bytes(m.faces.data(), m.faces.size() * sizeof(Face));
}

std::string overrides_text(const ParamOverrides& p)
{
    std::string s;
    for (const auto& [k, v] : p) s += k + "=" + v + ";";
    return s;
}

//! The id, version and every effective parameter of a component, defaults included: a plugin
//! update or a changed default must miss the cache, not reuse results made by the old code.
std::string component_text(Registry& reg, ComponentKind kind, const std::string& name,
                           const ParamOverrides& overrides)
{
    const ComponentInfo& info = reg.find(kind, name);
    std::string s = info.id + "@" + info.version;
    for (const auto& [k, v] : Registry::params_for(info, overrides).values()) {
        std::visit([&](const auto& x) { s += ";" + k + "=" + json(x).dump(); }, v);
    }
    return s;
}

json read_json_file(const fs::path& p)
{
    return json::parse(read_file(p));
}

}  // namespace

std::vector<StudyTask> plan_study(const StudySpec& spec)
{
    std::vector<StudyTask> tasks;
    for (const auto& d : spec.datasets) {
        for (const auto& l : spec.levels) {
            for (const auto& m : spec.methods) {
                tasks.push_back({tasks.size(), &d, &m, &l, nullptr});
            }
        }
        for (const auto& p : spec.precomputed) {
            if (p.dataset == d.name) {
                tasks.push_back({tasks.size(), &d, nullptr, nullptr, &p});
            }
        }
    }
    return tasks;
}

std::string StudyTask::label() const
{
    return dataset->name + " / " + (precomputed ? precomputed->method : method->label) + " / " +
           (precomputed ? precomputed->level : level->label);
}

std::string mesh_content_hash(const TriangleMesh& mesh)
{
    Hasher h;
    hash_mesh(h, mesh);
    return h.hex();
}

StudyRow run_study_task(Registry& reg, const StudySpec& spec, const StudyTask& c,
                        const std::shared_ptr<const TriangleMesh>& reference_mesh,
                        const std::string& reference_hash, const fs::path& out_dir, int threads,
                        bool cached_only, Progress& task)
{
    const TriangleMesh& reference = *reference_mesh;
    const ParamOverrides& metric_overrides = spec.metric_params;
    auto missing = [&](const char* what) {
        throw Error("study: task " + std::to_string(c.id) + " (" + c.label() + ") has no " + what +
                    " in " + (out_dir / "cache").string() +
                    " (see meshdiff study SPEC --out DIR --status)");
    };
    StudyRow row;
    row.dataset = c.dataset->name;
    TriangleMesh simplified;
    std::string simplified_hash;
    if (c.precomputed) {
        row.method = c.precomputed->method;
        row.method_id = "precomputed";
        row.level = c.precomputed->level;
        simplified = load_mesh(reg, c.precomputed->source);
        row.mesh_path = c.precomputed->source;
        simplified_hash = mesh_content_hash(simplified);
    } else {
        row.method = c.method->label;
        row.method_id = c.method->id;
        row.level = c.level->label;
        Hasher h;
        h.text(reference_hash);
        h.text(c.method->id);
        h.text(overrides_text(c.method->params));
        h.text(component_text(reg, ComponentKind::Simplifier, c.method->id, c.method->params));
        h.text(std::to_string(static_cast<int>(c.level->target.kind)) + ":" +
               fmt_num(c.level->target.value, "%.17g") +
               (c.level->target.percent_of_diagonal ? "%" : ""));
        h.text(std::string(version()));
        simplified_hash = h.hex();
        const fs::path mesh_path = out_dir / "cache" / (simplified_hash + ".ply");
        const fs::path summary_path = out_dir / "cache" / (simplified_hash + ".json");
        json summary;
        if (fs::exists(mesh_path) && fs::exists(summary_path)) {
            simplified = load_mesh(reg, mesh_path.string());
            summary = read_json_file(summary_path);
            row.simplify_cached = true;
        } else {
            if (cached_only) {
                missing("simplified mesh");
            }
            SimplifyRun run = run_simplify(reg, reference, c.dataset->source, c.method->id,
                                           c.level->target, c.method->params, task);
            simplified = std::move(run.result.mesh);
            summary = run.summary;
            // Each cache file is written whole under a temporary name, then renamed: two
            // studies (or Slurm tasks) sharing the cache write the same bytes to the same name.
            save_mesh(reg, simplified, mesh_path);
            write_file_atomic(summary_path, summary.dump(2) + "\n");
        }
        row.mesh_path = mesh_path;
        row.target = summary["target"];
        row.time_s = summary["time_s"].get<double>();
        row.reported_error = summary["reported_error"].get<double>();
        row.compressed_bytes = summary["compressed_bytes"].get<std::uint64_t>();
        row.warnings = summary["warnings"].get<std::vector<std::string>>();
    }
    row.faces = simplified.n_faces();
    row.vertices = simplified.n_vertices();

    const bool ref_base = spec.base == "reference";
    row.reference_is_base = ref_base;
    Hasher h;
    h.text(reference_hash);
    h.text(simplified_hash);
    h.text(spec.base);
    for (const auto& m : spec.metrics) h.text(m);
    h.text(overrides_text(metric_overrides));
    if (spec.metrics.empty()) {
        for (const std::string& id : default_metrics(reg, metric_overrides)) {
            h.text(component_text(reg, ComponentKind::Metric, id, metric_overrides));
        }
    }
    for (const auto& m : spec.metrics) {
        h.text(component_text(reg, ComponentKind::Metric, m, metric_overrides));
    }
    h.text(std::to_string(spec.seed));
    char max[32];
    std::snprintf(max, sizeof max, "%.17g", spec.overflow_threshold);
    h.text(max);
    h.text(std::to_string(spec.stats_exclude));
    h.text(std::string(version()));
    const fs::path report_path = out_dir / "cache" / (h.hex() + ".report.json");
    const fs::path fields_path = out_dir / "cache" / (h.hex() + ".fields.ply");
    row.fields_path = fields_path;
    row.report_path = report_path;
    if (fs::exists(report_path) && fs::exists(fields_path)) {
        row.report = report_from_json(read_json_file(report_path));
        declare_contributions(reg, row.report, metric_overrides);
        row.compare_cached = true;
        return row;
    }
    if (cached_only) {
        missing("comparison");
    }
    CompareSettings cs;
    cs.base = ref_base ? c.dataset->source : row.mesh_path.string();
    cs.other = ref_base ? row.mesh_path.string() : c.dataset->source;
    cs.metrics = spec.metrics;
    cs.overrides = metric_overrides;
    cs.seed = spec.seed;
    cs.overflow_threshold = spec.overflow_threshold;
    cs.stats_exclude = spec.stats_exclude;
    cs.threads = threads;
    CompareOutput out =
        ref_base ? compare_meshes(reg, reference_mesh, simplified, cs, task)
                 : compare_meshes(reg, std::make_shared<const TriangleMesh>(std::move(simplified)),
                                  reference, cs, task);
    row.report = std::move(out.report);
    TriangleMesh fields = *out.base;
    for (auto& f : out.vertex_fields) fields.set_vertex_field(f.name, std::move(f.values));
    save_mesh(reg, fields, fields_path);
    write_file_atomic(report_path, to_json(row.report).dump(2) + "\n");
    return row;
}

StudyOutput run_study(Registry& reg, const StudySpec& spec, const fs::path& out_dir, int threads,
                      bool quiet, std::ostream& log, Progress& progress, bool cached_only)
{
    checked_threads(threads);
    fs::create_directories(out_dir / "cache");
    const std::vector<StudyTask> combos = plan_study(spec);

    // Load each reference once; the combinations share them read-only.
    std::vector<std::shared_ptr<const TriangleMesh>> references(spec.datasets.size());
    std::vector<std::string> reference_hash(spec.datasets.size());
    for (std::size_t i = 0; i < spec.datasets.size(); ++i) {
        references[i] = std::make_shared<const TriangleMesh>(
            load_mesh(reg, spec.datasets[i].source, {}, progress));
        reference_hash[i] = mesh_content_hash(*references[i]);
    }
    // Components are created before the parallel loop (creation is once-only anyway).
    for (const auto& m : spec.methods) reg.simplifier(reg.find(ComponentKind::Simplifier, m.id));

    std::vector<StudyRow> rows(combos.size());
    std::atomic<std::size_t> done{0};
    std::mutex log_mutex;
    const auto start = std::chrono::steady_clock::now();
    auto report_progress = [&] {
        const std::size_t n = ++done;
        if (quiet)
            return;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double left =
            elapsed / static_cast<double>(n) * static_cast<double>(combos.size() - n);
        std::lock_guard lock(log_mutex);
        log << "study: " << n << "/" << combos.size() << " combinations done, "
            << fmt_num(elapsed, "%.1f") << " s elapsed, ~" << fmt_num(left, "%.0f") << " s left\n";
        log.flush();
    };

    // More threads than cores would only make TBB print that it ignores them.
    tbb::task_arena arena(threads > 0 ? std::min(threads, hardware_threads())
                                      : tbb::task_arena::automatic);
    std::vector<std::optional<std::string>> gather_errors(combos.size());
    arena.execute([&] {
        tbb::parallel_for(std::size_t{0}, combos.size(), [&](std::size_t i) {
            const StudyTask& c = combos[i];
            const std::size_t di = static_cast<std::size_t>(c.dataset - spec.datasets.data());
            // The combinations run at once: each reports nothing of its own, but stops when
            // the study is cancelled (Ctrl-C in Python, the GUI's cancel).
            Progress task([&progress](double, std::string_view) { return !progress.cancelled(); });
            // One thread each: the combinations are the parallel loop.
            if (!cached_only) {
                rows[i] = run_study_task(reg, spec, c, references[di], reference_hash[di], out_dir,
                                         1, false, task);
            } else {
                // The gather: whatever stops it names the task, so --status can be read next;
                // kept per task, so the error reported is the first task's at any thread count.
                try {
                    rows[i] = run_study_task(reg, spec, c, references[di], reference_hash[di],
                                             out_dir, 1, true, task);
                } catch (const Cancelled&) {
                    throw;
                } catch (const std::exception& e) {
                    const std::string what = e.what();
                    gather_errors[i] = what.rfind("study: task ", 0) == 0
                                           ? what
                                           : "study: task " + std::to_string(c.id) + " (" +
                                                 c.label() + "): " + what;
                }
            }
            report_progress();
        });
    });
    for (const auto& e : gather_errors) {
        if (e) {
            throw Error(*e);
        }
    }

    // The cache above is written as each combination finishes (a killed study resumes from it);
    // the outputs a reader opens (tables, plots, figures, the page) appear together at the end.
    OutputBatch batch;
    StudyOutput out;
    out.rows = std::move(rows);
    write_file_atomic(out_dir / "results.csv", study_csv(out.rows));
    write_file_atomic(out_dir / "tables.md", study_tables_markdown(spec, out.rows));
    out.files = {"results.csv", "tables.md"};

    // Plots: error against face count and against time, one line per method, per dataset.
    std::vector<StudyFigure> plots;
    fs::create_directories(out_dir / "plots");
    StemNames stems;  // one set of file-name parts for the plots and the figures
    std::vector<std::string> datasets;
    for (const auto& d : spec.datasets) datasets.push_back(d.name);
    for (const auto& d : datasets) {
        for (const bool by_time : {false, true}) {
            Plot p;
            std::string error_name;
            for (const auto& r : out.rows) {
                if (r.dataset != d)
                    continue;
                const double e = plotted_error(r, error_name);
                const double x = by_time ? r.time_s : static_cast<double>(r.faces);
                if (!std::isfinite(e) || (by_time && !(x > 0)))
                    continue;
                auto it = std::find_if(p.series.begin(), p.series.end(),
                                       [&](const PlotSeries& s) { return s.name == r.method; });
                if (it == p.series.end()) {
                    p.series.push_back({r.method, {}});
                    it = p.series.end() - 1;
                }
                it->points.emplace_back(x, e);
            }
            if (p.series.empty())
                continue;
            for (auto& s : p.series) std::sort(s.points.begin(), s.points.end());
            p.title = d + ": error against " + (by_time ? "simplification time" : "face count");
            p.x_label = by_time ? "time (s)" : "faces";
            p.y_label = error_name.empty() ? "error" : error_name;
            p.log_x = true;
            p.log_y = true;
            const std::string stem =
                "plots/" + stems(d) + (by_time ? "_error_time" : "_error_faces");
            write_file_atomic(out_dir / (stem + ".svg"), plot_svg(p));
            write_plot_png(p, out_dir / (stem + ".png"));
            plots.push_back({d, "", "", "", stem + ".png", p.title, "plot"});
            out.files.push_back(stem + ".svg");
            out.files.push_back(stem + ".png");
        }
    }

    std::vector<StudyFigure> figures;
    if (spec.images.enabled) {
        try {
            figures = write_study_images(reg, spec, out.rows, out_dir, stems);
        } catch (const render::GraphicsError& e) {
            // Tables without pictures are still worth having on a machine without EGL.
            log << "study: warning: no figures: " << e.what() << "\n";
        }
        for (const auto& f : figures) out.files.push_back(f.path);
    }
    write_index_html(spec, out.rows, figures, plots, out_dir / "index.html");
    out.files.push_back("index.html");
    batch.commit();
    return out;
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// `meshdiff study SPEC.json --out DIR` and `meshdiff demo`: methods x levels x metrics.
#include <filesystem>
#include <iostream>
#include <optional>

#include "meshdiff/engine/study.h"
#include "meshdiff/engine/study_slurm.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/mesh_io.h"
#include "command.h"
#include "meshdiff/engine/figure_range.h"

namespace meshdiff::cli {

namespace {

namespace fs = std::filesystem;

int run_study_command(Registry& reg, const Invocation& in, std::ostream& out)
{
    const auto out_dir = string_option(in, "out");
    if (!out_dir) {
        throw UsageError("study needs --out DIR");
    }
    const std::string executor = string_option(in, "executor").value_or("local");
    if (executor != "local" && executor != "slurm") {
        throw UsageError("--executor " + executor + ": expected local or slurm");
    }
    const bool status = in.vm["status"].as<bool>();
    const bool gather = in.vm["gather"].as<bool>();
    const bool dry_run = in.vm["dry-run"].as<bool>();
    std::optional<long long> task;
    if (in.vm.count("task")) {
        task = in.vm["task"].as<long long>();
    }
    if (int(status) + int(gather) + int(task.has_value()) > 1) {
        throw UsageError("--status, --gather and --task go one at a time");
    }
    if (task && *task < 0) {
        throw UsageError("--task " + std::to_string(*task) + ": expected a task number");
    }
    if ((dry_run || in.vm.count("slurm-args") || in.vm.count("max-parallel")) &&
        executor != "slurm") {
        throw UsageError("--dry-run, --slurm-args and --max-parallel need --executor slurm");
    }
    check_output_paths({{"SPEC", in.args[0]}}, {{"--out", *out_dir, true}});
    const fs::path spec_path = in.args[0];
    engine::StudySpec spec = engine::parse_study_spec(read_file(spec_path), spec_path, reg);
    // A study's parameters live in its spec (they make its cache keys); on the command line
    // only the figures' range may change, as `--set MAPPING.range=RULE`.
    const ComponentInfo& images_mapping = reg.find(ComponentKind::Mapping, spec.images.mapping);
    for (const auto& [key, value] : in.overrides) {
        if (key == images_mapping.id + ".range" ||
            key == std::string(images_mapping.short_name()) + ".range") {
            try {
                (void)engine::parse_range_rule(value);
            } catch (const ParamError& e) {
                throw UsageError(std::string("--set ") + key + ": " + e.what());
            }
            spec.images.range = value;
            spec.images.ranges.clear();
        } else {
            throw UsageError(
                "--set " + key +
                ": a study takes its parameters from its spec "
                "(\"methods\" and \"metrics\", with their \"params\"); on the command line only " +
                std::string(images_mapping.short_name()) +
                ".range=RULE, the figures' colour range");
        }
    }
    if (status) {
        out << "study " << spec.name << " in " << *out_dir << "\n"
            << engine::format_study_status(engine::study_status(spec, *out_dir));
        return 0;
    }
    if (task) {
        const engine::StudyRow row = engine::run_study_slurm_task(
            reg, spec, *out_dir, static_cast<std::size_t>(*task), in.threads);
        out << "task " << *task << " (" << row.dataset << " / " << row.method << " / " << row.level
            << "): " << row.faces << " faces"
            << (row.simplify_cached && row.compare_cached ? ", from the cache" : "") << "\n";
        return 0;
    }
    if (executor == "slurm" && !gather) {
        engine::SlurmOptions o;
        o.slurm_args = string_option(in, "slurm-args").value_or("");
        o.max_parallel = in.vm.count("max-parallel") ? in.vm["max-parallel"].as<int>() : 0;
        if (o.max_parallel < 0) {
            throw UsageError("--max-parallel " + std::to_string(o.max_parallel) +
                             ": expected a positive count");
        }
        o.dry_run = dry_run;
        o.threads = in.threads;
        const engine::SlurmSubmission sub =
            engine::submit_study_slurm(reg, spec, spec_path, *out_dir, o);
        if (dry_run) {
            if (!sub.array_script.empty()) {
                out << "# sbatch --parsable " << o.slurm_args << " array.sh\n"
                    << sub.array_script << "\n";
            }
            out << "# sbatch --parsable " << o.slurm_args
                << (sub.array_script.empty() ? "" : " --dependency=afterany:ARRAY_JOB")
                << " gather.sh\n"
                << sub.gather_script;
            return 0;
        }
        out << "study " << spec.name << ": " << sub.submitted.size() << " of "
            << engine::plan_study(spec).size() << " tasks submitted";
        if (!sub.array_job.empty()) {
            out << " as job array " << sub.array_job << " (tasks";
            for (const std::size_t id : sub.submitted) {
                out << " " << id;
            }
            out << "; --mem " << format_bytes(double(sub.array_memory)) << ")";
        }
        out << ", gather job " << sub.gather_job << "\n"
            << "  meshdiff study " << spec_path.string() << " --out " << *out_dir << " --status\n";
        return 0;
    }
    const engine::StudyOutput r = engine::run_study(reg, spec, *out_dir, in.threads, in.quiet,
                                                    std::cerr, Progress::none(), gather);
    std::size_t cached = 0;
    for (const auto& row : r.rows) {
        cached += row.simplify_cached && row.compare_cached ? 1 : 0;
    }
    out << "study " << spec.name << ": " << r.rows.size() << " combinations (" << cached
        << " from the cache), " << r.files.size() << " files in " << *out_dir << "\n"
        << "  " << (fs::path(*out_dir) / "index.html").string() << "\n"
        << "  " << (fs::path(*out_dir) / "tables.md").string() << "\n"
        << "  " << (fs::path(*out_dir) / "results.csv").string() << "\n";
    if (!in.quiet) {
        for (const auto& row : r.rows) {
            for (const auto& w : row.warnings) {
                out << "warning: " << row.dataset << " / " << row.method << " / " << row.level
                    << ": " << w << "\n";
            }
        }
    }
    return 0;
}

//! The demo's study: the paper's Table 3 case (an isosurface reduced to about 5.9k triangles)
//! on the built-in isosurface, every simplifier that is installed, every metric, with figures.
engine::StudySpec demo_spec(const Registry& reg, bool quick)
{
    engine::StudySpec spec;
    spec.name = "meshdiff demo: the built-in isosurface, every simplifier (paper Table 3)";
    spec.description =
        "gen:isosurface (40,760 triangles: three closed components, one of genus 1; the stand-in "
        "for the paper's wind-tunnel case study) reduced to 15% of its faces (about 6,100, the "
        "paper's Table 3 had 5,900) by each installed HMR method and compared with the original "
        "(BASE) on every metric.";
    spec.seed = 1;
    // --quick (CI): the same field extracted on a coarser grid, smaller pictures.
    spec.datasets = {{"isosurface", quick ? "gen:isosurface?resolution=36" : "gen:isosurface"}};
    for (const ComponentInfo* c : reg.components(ComponentKind::Simplifier)) {
        spec.methods.push_back({c->id, std::string(c->short_name()), {}});
    }
    if (spec.methods.empty()) {
        throw Error("the demo needs at least one simplifier plugin (none is loaded)");
    }
    spec.levels = {{"15% of the faces", {SimplifyTarget::Kind::Ratio, 0.15, false}}};
    spec.images.width = quick ? 240 : 480;
    spec.images.height = quick ? 200 : 400;
    spec.images.azimuth = 35;
    spec.images.elevation = 25;
    return spec;
}

int run_demo_command(Registry& reg, const Invocation& in, std::ostream& out)
{
    const fs::path dir = string_option(in, "out").value_or("meshdiff-demo");
    check_output_paths({}, {{"--out", dir.string(), true}});
    engine::StudySpec spec = demo_spec(reg, in.vm["quick"].as<bool>());
    // --set applies to the demo's metrics and simplifiers alike.
    spec.metric_params = in.overrides;
    for (auto& m : spec.methods) {
        m.params = in.overrides;
    }
    out << spec.name << "\n" << spec.description << "\n\n";
    const TriangleMesh iso = load_mesh(reg, "gen:isosurface", in.overrides);
    out << "$ meshdiff info gen:isosurface\n"
        << engine::format_summary(engine::mesh_summary(reg, iso, "gen:isosurface"));
    out << "\n$ meshdiff study (" << spec.methods.size() << " methods) --out " << dir.string()
        << "\n";
    const engine::StudyOutput r =
        engine::run_study(reg, spec, dir, in.threads, in.quiet, std::cerr);
    out << "\n" << engine::study_tables_markdown(spec, r.rows);
    out << "wrote " << r.files.size() << " files to " << dir.string() << ": open "
        << (dir / "index.html").string() << "\n";
    return 0;
}

}  // namespace

Command study_command()
{
    return {.name = "study",
            .synopsis = "study SPEC.json --out DIR",
            .summary =
                "simplifiers x levels x metrics: results.csv, tables.md, figures and "
                "index.html (cached: a rerun redoes only what changed)",
            .examples =
                "  meshdiff study examples/paper-foot.json --out foot-study\n"
                "  meshdiff study sweep.json --out /shared/sweep --executor slurm "
                "--slurm-args \"--partition=long\" --max-parallel 20\n"
                "  meshdiff study sweep.json --out /shared/sweep --status\n",
            .n_args = 1,
            .args_text = "one SPEC.json",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("out", po::value<std::string>(), "output folder")(
                        "executor", po::value<std::string>(),
                        "local (default: this process) or slurm (one job array of tasks and a "
                        "gather job, on the cache in DIR)")(
                        "slurm-args", po::value<std::string>(),
                        "passed to sbatch, e.g. \"--partition=long --time=2:00:00\"")(
                        "max-parallel", po::value<int>(),
                        "at most N tasks at once (the array's %N)")(
                        "dry-run", po::bool_switch(), "print the sbatch scripts, submit nothing")(
                        "status", po::bool_switch(),
                        "show done, pending, running and failed tasks of a Slurm run")(
                        "task", po::value<long long>(),
                        "run task ID of the plan (what each array element runs)")(
                        "gather", po::bool_switch(),
                        "write the outputs from the cache only (what the gather job runs)");
                },
            .kinds = {},
            .run = run_study_command};
}

Command demo_command()
{
    return {.name = "demo",
            .synopsis = "demo [--out DIR] [--quick]",
            .summary =
                "the main job on built-in data: every simplifier on the built-in "
                "isosurface, every metric; tables, figures, index.html (meshdiff-demo/)",
            .examples = "  meshdiff demo\n  meshdiff demo --quick --out /tmp/demo\n",
            .n_args = 0,
            .args_text = "no arguments",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("out", po::value<std::string>(),
                                    "output folder (meshdiff-demo)")(
                        "quick", po::bool_switch(), "a smaller isosurface and pictures (CI)");
                },
            .kinds = {},
            .run = run_demo_command};
}

}  // namespace meshdiff::cli

// SPDX-License-Identifier: MIT
// `meshdiff simplify IN OUT --method ID (--faces N | --ratio R | --max-error E)`.
#include "meshdiff/engine/memory_estimate.h"
#include "meshdiff/engine/simplify.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "command.h"

namespace meshdiff::cli {

namespace {

engine::TargetSpec target_option(const Invocation& in)
{
    const auto& vm = in.vm;
    const auto given = vm.count("faces") + vm.count("ratio") + vm.count("max-error");
    if (given > 1) {
        throw UsageError("give only one of --faces, --ratio and --max-error");
    }
    if (vm.count("faces")) {
        return {SimplifyTarget::Kind::FaceCount, vm["faces"].as<double>()};
    }
    if (vm.count("ratio")) {
        return {SimplifyTarget::Kind::Ratio, vm["ratio"].as<double>()};
    }
    if (vm.count("max-error")) {
        try {
            return engine::parse_max_error(vm["max-error"].as<std::string>());
        } catch (const ParamError& e) {
            throw UsageError(e.what());
        }
    }
    throw UsageError("simplify needs one of --faces N, --ratio R or --max-error E");
}

int run_simplify_command(Registry& reg, const Invocation& in, std::ostream& out)
{
    const auto method = string_option(in, "method");
    if (!method) {
        throw UsageError("simplify needs --method ID (see meshdiff plugins)");
    }
    const engine::TargetSpec target = target_option(in);
    // The outputs and the writer are checked before the work starts, so a bad OUT extension, a
    // missing folder or an OUT that is IN fails fast.
    const auto report = string_option(in, "report");
    std::vector<OutputTarget> outputs{{"OUT", in.args[1]}};
    if (report) {
        outputs.push_back({"--report", *report, false, true});
    }
    check_output_paths({{"IN", in.args[0]}}, outputs);
    reg.writer_for(in.args[1]);
    Progress progress = make_progress(in);
    // Before the minutes of loading: a run that cannot fit stops here, with the estimate.
    engine::check_memory(
        engine::estimate_simplify(reg, peek_mesh_counts(reg, in.args[0], in.overrides), *method));
    const TriangleMesh input = load_mesh(reg, in.args[0], in.overrides, progress, in.threads);
    const engine::SimplifyRun run =
        engine::run_simplify(reg, input, in.args[0], *method, target, in.overrides, progress);
    OutputBatch batch;  // OUT and the report appear together
    save_mesh(reg, run.result.mesh, in.args[1], in.overrides);
    if (report) {
        write_file_atomic(*report, run.summary.dump(2) + "\n");
    }
    batch.commit();
    progress.report(1.0, "");  // the bar's line is cleared before the summary
    if (report == "-") {
        return 0;  // standard output holds the JSON alone
    }
    out << engine::format_simplify_line(run.summary) << "\n";
    if (!in.quiet) {
        for (const auto& w : run.result.warnings) {
            out << "warning: " << w << "\n";
        }
    }
    return 0;
}

}  // namespace

Command simplify_command()
{
    return {
        .name = "simplify",
        .synopsis = "simplify IN OUT --method ID (--faces N | --ratio R | --max-error E)",
        .summary = "one HMR method on one mesh",
        .examples =
            "  meshdiff simplify cow.off cow_1000.off --method quadric --faces 1000\n"
            "  meshdiff simplify bunny.ply b.ply --method envelope --max-error 0.5%diag\n"
            "  meshdiff simplify in.obj out.obj --method jade --ratio 0.1 --report s.json\n",
        .n_args = 2,
        .args_text = "IN and OUT",
        .add_options =
            [](po::options_description& d) {
                d.add_options()("method", po::value<std::string>(), "simplifier id or short name")(
                    "faces", po::value<double>(), "target face count")(
                    "ratio", po::value<double>(), "target fraction of the input faces, in (0, 1]")(
                    "max-error", po::value<std::string>(),
                    "error bound, mesh units or a percentage of the diagonal (0.5%diag)")(
                    "report", po::value<std::string>(),
                    "write the JSON summary to FILE (- for standard output)");
            },
        .kinds =
            [](const Invocation&) {
                return std::vector{ComponentKind::Reader, ComponentKind::Writer,
                                   ComponentKind::Metric, ComponentKind::Simplifier};
            },
        .run = run_simplify_command};
}

}  // namespace meshdiff::cli

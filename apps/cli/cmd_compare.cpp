// SPDX-License-Identifier: MIT
// `meshdiff compare BASE OTHER [options]`: the paper's comparison (DESIGN §2, §4).
#include <cmath>
#include <filesystem>
#include <tuple>

#include <boost/tokenizer.hpp>

#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/renderer.h"
#include "command.h"
#include "meshdiff/log.h"
#include "heap_prefault.h"

namespace meshdiff::cli {

namespace {

namespace fs = std::filesystem;

// The comma-separated names of option `key`; empty when it was not given.
std::vector<std::string> name_list(const Invocation& in, const char* key)
{
    std::vector<std::string> names;
    const auto text = string_option(in, key);
    if (!text) {
        return names;
    }
    const boost::char_separator<char> comma(",");
    for (const std::string& name : boost::tokenizer<boost::char_separator<char>>(*text, comma)) {
        names.push_back(name);
    }
    if (names.empty()) {
        throw UsageError(std::string("--") + key + " needs at least one name");
    }
    return names;
}

int run_compare_command(Registry& reg, const Invocation& in, std::ostream& out)
{
    const auto report = string_option(in, "report");
    const auto csv = string_option(in, "csv");
    const auto fields = string_option(in, "fields");
    const auto images = string_option(in, "images");
    engine::CompareSettings s;
    s.base = in.args[0];
    s.other = in.args[1];
    s.metrics = name_list(in, "metrics");
    s.overrides = in.overrides;
    s.both_directions = in.vm["both-directions"].as<bool>();
    s.seed = parse_unsigned(in.vm["seed"].as<std::string>(), "--seed");
    s.threads = in.threads;
    s.bins = in.vm["bins"].as<int>();
    if (s.bins < 1 || s.bins > 100000) {
        throw UsageError("--bins must be in [1, 100000]");
    }
    try {
        s.stats_exclude = engine::stats_exclude_bits(name_list(in, "stats-exclude"));
    } catch (const InvalidInputError& e) {
        throw UsageError(std::string("--stats-exclude: ") + e.what());
    }
    s.overflow_threshold = in.vm["overflow-threshold"].as<double>();
    if (!(s.overflow_threshold > 0) || !std::isfinite(s.overflow_threshold)) {
        throw UsageError("--overflow-threshold must be a finite number > 0");
    }
    s.full_summaries = report.has_value();
    // The outputs are checked before minutes of work: names, folders, formats, and that none
    // replaces an input or another output.
    std::vector<OutputTarget> outputs;
    if (report) {
        outputs.push_back({"--report", *report, false, true});
    }
    if (csv) {
        outputs.push_back({"--csv", *csv, false, true});
    }
    if (fields) {
        outputs.push_back({"--fields", *fields});
    }
    if (images) {
        outputs.push_back({"--images", *images, true});
    }
    check_output_paths({{"BASE", s.base}, {"OTHER", s.other}}, outputs);
    if (fields) {
        // Only PLY holds per-vertex properties: OFF or OBJ would drop every field in silence.
        fs::path stem = *fields;
        if (stem.extension() == ".gz") {
            stem = stem.stem();
        }
        if (stem.extension() != ".ply") {
            throw UsageError("--fields " + *fields + ": " +
                             (stem.extension().empty() ? std::string("no format")
                                                       : stem.extension().string().substr(1)) +
                             " cannot hold per-vertex fields; give a .ply name");
        }
        reg.writer_for(*fields);
    }
    const bool to_stdout = report == "-" || csv == "-";
    s.keep_fields = csv || fields || images;
    s.keep_other = images.has_value();
    engine::ImageSettings is;
    if (images) {
        is.dir = *images;
        is.mapping = string_option(in, "mapping").value_or("");
        is.overrides = in.overrides;
        if (const auto view = view_option(in)) {
            std::tie(is.azimuth, is.elevation) = *view;
        }
        if (const auto size = size_option(in)) {
            std::tie(is.panel_width, is.panel_height) = *size;
        }
        if (const auto shading = shading_option(in)) {
            is.shading = *shading;
        }
        is.bins = s.bins;
        is.base_name = s.base;
        is.other_name = s.other;
        if (const auto fields = string_option(in, "image-fields")) {
            boost::char_separator<char> comma(",");
            for (const auto& f : boost::tokenizer<boost::char_separator<char>>(*fields, comma)) {
                is.fields.push_back(f);
            }
            if (is.fields.empty()) {
                throw UsageError("--image-fields expects field names or all");
            }
        }
        is.animation = in.vm["animation"].as<bool>();
    } else if (in.vm.count("image-fields") || in.vm["animation"].as<bool>()) {
        throw UsageError("--image-fields and --animation need --images DIR");
    }
    // The GL context and shaders get ready while the comparison runs.
    std::optional<render::PreparedRenderer> gl;
    if (images) {
        gl.emplace();
    }
    prefault_for_inputs({s.base, s.other}, s.threads);
    Progress progress = make_progress(in);
    engine::CompareOutput r = engine::run_compare(reg, s, progress);
    if (log_enabled(LogLevel::Info)) {
        for (const auto& [stage, seconds] : r.report.timings) {
            char line[160];
            std::snprintf(line, sizeof line, "compare: %s %.3f s", stage.c_str(), seconds);
            log_message(LogLevel::Info, line);
        }
    }
    OutputBatch batch;  // every output appears at the end together, or none does
    if (report) {
        write_file_atomic(*report, engine::to_json(r.report).dump(2) + "\n");
    }
    if (csv) {
        write_file_atomic(*csv, [&](ByteSink& sink) {
            engine::write_fields_csv(sink, *r.base, r.vertex_fields);
        });
    }
    const std::size_t pictures =
        images ? engine::write_images(reg, r, is, progress, &*gl).size() : 0;
    if (fields) {
        // Last, since it takes the fields over instead of copying them once more.
        TriangleMesh m = *r.base;
        for (auto& f : r.vertex_fields) {
            m.set_vertex_field(f.name, std::move(f.values));
        }
        for (auto& f : r.face_fields) {
            m.set_face_field(f.name, std::move(f.values));
        }
        save_mesh(reg, m, *fields, in.overrides);
    }
    batch.commit();
    progress.report(1.0, "");  // the bar's line is cleared before the summary
    if (!in.quiet && !to_stdout) {
        out << "base:  " << s.base << " (" << r.report.base.vertices << " vertices, "
            << r.report.base.faces << " faces)\n"
            << "other: " << s.other << " (" << r.report.other.vertices << " vertices, "
            << r.report.other.faces << " faces)\n"
            << engine::format_report(r.report);
        if (images) {
            out << "images: " << pictures << " files in " << *images << "\n";
        }
    }
    return 0;
}

}  // namespace

Command compare_command()
{
    return {
        .name = "compare",
        .synopsis = "compare BASE OTHER [options]",
        .summary = "the paper's comparison; BASE is the pivot mesh",
        .examples =
            "  meshdiff compare bun_zipper.ply bun_zipper_res3.ply --report r.json --csv r.csv\n"
            "  meshdiff compare a.off b.off --metrics distance,hausdorff --both-directions\n"
            "  meshdiff compare cow.off cow_coarse.off --images out/ --mapping viridis\n",
        .n_args = 2,
        .args_text = "BASE and OTHER",
        .add_options =
            [](po::options_description& d) {
                d.add_options()("metrics", po::value<std::string>(),
                                "comma-separated metric ids or short names (default: every "
                                "metric plugin)")("both-directions", po::bool_switch(),
                                                  "also OTHER as base, under \"reverse\"")(
                    "report", po::value<std::string>(),
                    "write the JSON report to FILE (- for standard output)")(
                    "csv", po::value<std::string>(),
                    "write one row per BASE vertex to FILE (- for standard output)")(
                    "fields", po::value<std::string>(),
                    "write BASE with every field as PLY to FILE")(
                    "seed", po::value<std::string>()->default_value("0"),
                    "seed of every random sampling")("bins", po::value<int>()->default_value(64),
                                                     "histogram bins in the report")(
                    "overflow-threshold", po::value<double>()->default_value(3.4e10, "3.4e10"),
                    "MAX: values of larger magnitude are overflowed, counted apart from the "
                    "statistics (the paper's 3.4e10)")(
                    "stats-exclude", po::value<std::string>(),
                    "keep BASE's boundary and/or non_manifold vertices out of every per-vertex "
                    "statistic (comma-separated; default: none, as the paper); the report counts "
                    "them")("images", po::value<std::string>(),
                            "write the figures (triptychs, colour bars, histograms, side by side, "
                            "overlay) to DIR")(
                    "image-fields", po::value<std::string>(),
                    "fields to draw with --images, comma-separated, or all (default: the main "
                    "field of each metric: distance, signed_distance, the curvature "
                    "differences)")("animation", po::bool_switch(),
                                    "with --images: also the ranked animation of the first "
                                    "field (a strip and 24 numbered frames)");
                add_picture_options(d, "WxH of each view of --images (560x480)");
            },
        .kinds =
            [](const Invocation& in) {
                std::vector kinds{ComponentKind::Reader, ComponentKind::Writer,
                                  ComponentKind::Metric};
                if (in.vm.count("images")) {
                    kinds.push_back(ComponentKind::Mapping);
                }
                return kinds;
            },
        .run = run_compare_command};
}

}  // namespace meshdiff::cli

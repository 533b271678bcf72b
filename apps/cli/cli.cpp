// SPDX-License-Identifier: MIT
#include "cli.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>
#include <tuple>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/version.h"
#include "compare.h"
#include "images.h"
#include "render_cmd.h"
#include "simplify.h"
#include "study.h"
#include "summary.h"

namespace meshdiff::cli {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

//! Thrown for bad usage (exit status 2).
struct UsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

constexpr const char* usage_text = R"(usage: meshdiff COMMAND [options]

commands:
  plugins [--json]          every loaded component: kind, id, description, parameters
  info MESH [--json]        counts, topology, area and volume of one mesh (file or gen: URI)
  compare BASE OTHER        the paper's comparison; BASE is the pivot mesh
          [--metrics a,b] [--both-directions] [--report R.json] [--csv R.csv]
          [--fields R.ply] [--seed N] [--threads N] [--bins N] [--images DIR]
  simplify IN OUT           one HMR method: --method ID (--faces N | --ratio R |
          --max-error E[%diag]) [--set ID.key=v] [--report R.json]
  study SPEC.json --out DIR simplifiers x levels x metrics: results.csv, tables.md,
                            figures and index.html (cached: a rerun redoes only what changed)
  render MESH -o OUT.png    offscreen picture of a mesh, or of a field on it with a colour bar
          [--field NAME [--from FIELDS.ply]] [--mapping ID] [--view AZ,EL]
          [--size WxH] [--shading flat|smooth|wireframe|wireframe-shaded]
  demo [--out DIR] [--quick] the main job on built-in data: every simplifier on the built-in
                            isosurface, every metric; tables, figures, index.html (meshdiff-demo/)

MESH is a file (.off .obj .ply .stl .wrl .iv, optionally .gz) or a generator URI such as
gen:icosphere?subdivisions=4, gen:torus?major=1&minor=0.3, gen:isosurface?resolution=60.

options:
)";

struct Options
{
    std::string command;
    std::vector<std::string> args;
    std::vector<std::string> plugin_dirs;
    ParamOverrides overrides;
    bool json = false;
    bool quiet = false;
    bool quick = false;
    std::string out_dir;
    std::vector<std::string> metrics;
    bool both_directions = false;
    std::string report, csv, fields;
    std::uint64_t seed = 0;
    int threads = 0;
    int bins = 64;
    std::string method;
    std::optional<TargetSpec> target;
    std::string images, output, field, from, mapping;
    std::optional<std::pair<double, double>> view;
    std::optional<std::pair<int, int>> size;
    render::Shading shading = render::Shading::Smooth;
};

po::options_description option_descriptions()
{
    po::options_description d;
    d.add_options()("help,h", "show this help")("version", "print the version")(
        "json", po::bool_switch(), "machine-readable output (plugins, info)")(
        "plugin-dir", po::value<std::vector<std::string>>()->composing(),
        "also load plugins from DIR (repeatable); MESHDIFF_PLUGIN_PATH is read too")(
        "set", po::value<std::vector<std::string>>()->composing(),
        "ID.key=value: set a component parameter, e.g. --set reader.stl.weld=false")(
        "out", po::value<std::string>(), "output folder (study, demo)")(
        "quick", po::bool_switch(), "demo: a smaller isosurface and pictures (CI)")(
        "quiet,q", po::bool_switch(), "no progress or warnings")(
        "metrics", po::value<std::string>(),
        "compare: comma-separated metric ids or short names "
        "(default: every metric plugin)")("both-directions", po::bool_switch(),
                                          "compare: also OTHER as base, under \"reverse\"")(
        "report", po::value<std::string>(), "compare: write the JSON report to FILE")(
        "csv", po::value<std::string>(), "compare: write one row per BASE vertex to FILE")(
        "fields", po::value<std::string>(), "compare: write BASE with every field as PLY to FILE")(
        "seed", po::value<std::uint64_t>()->default_value(0), "seed of every random sampling")(
        "threads", po::value<int>()->default_value(0), "threads (0 = all cores)")(
        "bins", po::value<int>()->default_value(64), "histogram bins in the report")(
        "method", po::value<std::string>(), "simplify: simplifier id or short name")(
        "faces", po::value<double>(), "simplify: target face count")(
        "ratio", po::value<double>(), "simplify: target fraction of the input faces, in (0, 1]")(
        "max-error", po::value<std::string>(),
        "simplify: error bound, mesh units or a percentage of the diagonal (0.5%diag)");
    d.add_options()("images", po::value<std::string>(),
                    "compare: write the figures (triptychs, colour bars, histograms, "
                    "side by side, overlay) to DIR")("output,o", po::value<std::string>(),
                                                     "render: the PNG to write")(
        "field", po::value<std::string>(), "render: the per-vertex field to show")(
        "from", po::value<std::string>(), "render: the file holding --field (compare --fields)")(
        "mapping", po::value<std::string>(),
        "render, compare --images: mapping id or short name (default rainbow; coolwarm for "
        "signed fields)")("view", po::value<std::string>(),
                          "render, compare --images: AZIMUTH,ELEVATION in degrees (30,20)")(
        "size", po::value<std::string>(),
        "render: WxH of the picture (1024x768); compare --images: of each view (560x480)")(
        "shading", po::value<std::string>(),
        "render, compare --images: flat, smooth (default), "
        "wireframe or wireframe-shaded");
    return d;
}

std::string usage()
{
    std::ostringstream s;
    s << usage_text << option_descriptions();
    return s.str();
}

std::optional<Options> parse(const std::vector<std::string>& args, std::ostream& out)
{
    po::options_description all = option_descriptions();
    all.add_options()("command", po::value<std::string>())("args",
                                                           po::value<std::vector<std::string>>());
    po::positional_options_description pos;
    pos.add("command", 1).add("args", -1);
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw UsageError(e.what());
    }
    if (vm.count("help")) {
        out << usage();
        return std::nullopt;
    }
    if (vm.count("version")) {
        out << "meshdiff " << version() << "\n";
        return std::nullopt;
    }
    Options o;
    if (!vm.count("command")) {
        throw UsageError("no command given");
    }
    o.command = vm["command"].as<std::string>();
    if (vm.count("args")) {
        o.args = vm["args"].as<std::vector<std::string>>();
    }
    if (vm.count("plugin-dir")) {
        o.plugin_dirs = vm["plugin-dir"].as<std::vector<std::string>>();
    }
    if (vm.count("set")) {
        for (const auto& kv : vm["set"].as<std::vector<std::string>>()) {
            const auto eq = kv.find('=');
            const auto dot = kv.find('.');
            if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
                throw UsageError("--set expects ID.key=value, got '" + kv + "'");
            }
            o.overrides[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
    }
    o.json = vm["json"].as<bool>();
    o.quiet = vm["quiet"].as<bool>();
    o.quick = vm["quick"].as<bool>();
    if (vm.count("out")) {
        o.out_dir = vm["out"].as<std::string>();
    }
    if (vm.count("metrics")) {
        std::string list = vm["metrics"].as<std::string>();
        std::size_t start = 0;
        while (start <= list.size()) {
            const auto comma = list.find(',', start);
            const std::string name =
                list.substr(start, comma == std::string::npos ? comma : comma - start);
            if (!name.empty()) {
                o.metrics.push_back(name);
            }
            if (comma == std::string::npos) {
                break;
            }
            start = comma + 1;
        }
        if (o.metrics.empty()) {
            throw UsageError("--metrics needs at least one metric");
        }
    }
    o.both_directions = vm["both-directions"].as<bool>();
    for (auto [key, dest] :
         {std::pair{"report", &o.report}, {"csv", &o.csv}, {"fields", &o.fields}}) {
        if (vm.count(key)) {
            *dest = vm[key].as<std::string>();
        }
    }
    if (vm.count("method")) {
        o.method = vm["method"].as<std::string>();
    }
    const int targets =
        static_cast<int>(vm.count("faces") + vm.count("ratio") + vm.count("max-error"));
    if (targets > 1) {
        throw UsageError("give only one of --faces, --ratio and --max-error");
    }
    if (vm.count("faces")) {
        o.target = TargetSpec{SimplifyTarget::Kind::FaceCount, vm["faces"].as<double>()};
    } else if (vm.count("ratio")) {
        o.target = TargetSpec{SimplifyTarget::Kind::Ratio, vm["ratio"].as<double>()};
    } else if (vm.count("max-error")) {
        try {
            o.target = parse_max_error(vm["max-error"].as<std::string>());
        } catch (const ParamError& e) {
            throw UsageError(e.what());
        }
    }
    o.seed = vm["seed"].as<std::uint64_t>();
    o.threads = vm["threads"].as<int>();
    o.bins = vm["bins"].as<int>();
    for (auto [key, dest] : {std::pair{"images", &o.images},
                             {"output", &o.output},
                             {"field", &o.field},
                             {"from", &o.from},
                             {"mapping", &o.mapping}}) {
        if (vm.count(key)) {
            *dest = vm[key].as<std::string>();
        }
    }
    try {
        if (vm.count("view")) {
            o.view = parse_view(vm["view"].as<std::string>());
        }
        if (vm.count("size")) {
            o.size = parse_size(vm["size"].as<std::string>());
        }
        if (vm.count("shading")) {
            o.shading = render::parse_shading(vm["shading"].as<std::string>());
        }
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    }
    if (o.threads < 0 || o.bins < 1 || o.bins > 100000) {
        throw UsageError("--threads must be >= 0 and --bins in [1, 100000]");
    }
    return o;
}

void expect_args(const Options& o, std::size_t n, const char* what)
{
    if (o.args.size() != n) {
        throw UsageError(o.command + " expects " + what);
    }
}

// Every --set key must name a loaded component and one of its parameters: a typo is an error,
// not a silently ignored setting.
void check_overrides(const Registry& reg, const ParamOverrides& overrides)
{
    for (const auto& [k, v] : overrides) {
        const auto last = k.rfind('.');
        const std::string id = k.substr(0, last);
        const ComponentInfo* hit = nullptr;
        for (const auto* c : reg.components()) {
            if (c->id == id || (id.find('.') == std::string::npos && c->short_name() == id)) {
                hit = c;
                break;
            }
        }
        if (!hit) {
            throw ParamError("--set " + k + ": no component '" + id + "'");
        }
        Registry::params_for(*hit, {{k, v}});
    }
}

json param_json(const ParamSpec& s)
{
    json j;
    j["key"] = s.key;
    j["label"] = s.label;
    j["type"] = std::string(to_string(s.type));
    std::visit([&](const auto& v) { j["default"] = v; }, s.default_value);
    j["min"] = s.min ? json(*s.min) : json(nullptr);
    j["max"] = s.max ? json(*s.max) : json(nullptr);
    if (!s.choices.empty()) {
        j["choices"] = s.choices;
    }
    j["unit"] = std::string(to_string(s.unit));
    j["help"] = s.help;
    j["advanced"] = s.advanced;
    return j;
}

int cmd_plugins(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 0, "no arguments");
    if (o.json) {
        json list = json::array();
        for (const auto* c : reg.components()) {
            json j;
            j["id"] = c->id;
            j["kind"] = std::string(to_string(c->kind));
            j["name"] = c->display_name;
            j["description"] = c->description;
            j["version"] = c->version;
            j["library"] = reg.origin(*c);
            if (!c->extensions.empty()) {
                j["extensions"] = c->extensions;
            }
            if (!c->schemes.empty()) {
                j["schemes"] = c->schemes;
            }
            j["params"] = json::array();
            for (const auto& p : c->params) {
                j["params"].push_back(param_json(p));
            }
            list.push_back(j);
        }
        json errors = json::array();
        for (const auto& e : reg.load_errors()) {
            errors.push_back({{"path", e.path}, {"reason", e.reason}});
        }
        out << json{{"components", list}, {"load_errors", errors}}.dump(2) << "\n";
        return Success;
    }
    std::optional<ComponentKind> kind;
    for (const auto* c : reg.components()) {
        if (kind != c->kind) {
            kind = c->kind;
            out << (c == reg.components().front() ? "" : "\n") << to_string(c->kind) << "s:\n";
        }
        out << "  " << c->id << "  " << c->display_name << " (" << c->version << ")";
        for (const auto& e : c->extensions) {
            out << " " << e;
        }
        for (const auto& s : c->schemes) {
            out << " " << s << ":";
        }
        out << "\n      " << c->description << "\n";
        for (const auto& p : c->params) {
            out << "      --set " << c->short_name() << "." << p.key << "="
                << format_param(p.default_value) << "  [" << to_string(p.type);
            if (p.min || p.max) {
                out << " " << (p.min ? format_param(*p.min) : "") << ".."
                    << (p.max ? format_param(*p.max) : "");
            }
            for (std::size_t i = 0; i < p.choices.size(); ++i) {
                out << (i ? "|" : " ") << p.choices[i];
            }
            if (p.unit != Unit::None) {
                out << ", " << to_string(p.unit);
            }
            out << "]  " << p.help << "\n";
        }
    }
    return Success;
}

int cmd_info(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 1, "one MESH");
    const TriangleMesh mesh = load_mesh(reg, o.args[0], o.overrides, Progress::none(), o.threads);
    const json s = mesh_summary(reg, mesh, o.args[0]);
    out << (o.json ? s.dump(2) + "\n" : format_summary(s));
    return Success;
}

// Progress on stderr, only when it is a terminal and --quiet is not given.
Progress make_progress(const Options& o)
{
    if (o.quiet || !isatty(STDERR_FILENO)) {
        return Progress();
    }
    return Progress([last = std::string()](double f, std::string_view stage) mutable {
        const std::string line = std::string(stage) + " " + std::to_string(int(f * 100)) + "%";
        if (line != last) {
            std::fprintf(stderr, "\r\033[Kmeshdiff: %s", line.c_str());
            if (f >= 1) {
                std::fprintf(stderr, "\r\033[K");
            }
            last = line;
        }
        return true;
    });
}

int cmd_compare(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 2, "BASE and OTHER");
    CompareSettings s;
    s.base = o.args[0];
    s.other = o.args[1];
    s.metrics = o.metrics;
    s.overrides = o.overrides;
    s.both_directions = o.both_directions;
    s.seed = o.seed;
    s.threads = o.threads;
    s.bins = o.bins;
    s.full_summaries = !o.report.empty();
    s.keep_fields = !o.csv.empty() || !o.fields.empty() || !o.images.empty();
    s.keep_other = !o.images.empty();
    // Only where freed heap stays in the process: the executable's restart sets these.
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    s.prefault = tunables != nullptr &&
                 std::string_view(tunables).find(malloc_tunables) != std::string_view::npos;
    Progress progress = make_progress(o);
    const CompareOutput r = run_compare(reg, s, progress);
    if (!o.report.empty()) {
        write_file_atomic(o.report, r.report.dump(2) + "\n");
    }
    if (!o.csv.empty()) {
        write_file_atomic(o.csv, fields_csv(r.base, r.vertex_fields));
    }
    if (!o.fields.empty()) {
        TriangleMesh m = r.base;
        for (const auto& f : r.vertex_fields) {
            m.set_vertex_field(f.name, f.values);
        }
        for (const auto& f : r.face_fields) {
            m.set_face_field(f.name, f.values);
        }
        save_mesh(reg, m, o.fields, o.overrides);
    }
    std::size_t pictures = 0;
    if (!o.images.empty()) {
        ImageSettings is;
        is.dir = o.images;
        is.mapping = o.mapping;
        is.overrides = o.overrides;
        if (o.view) {
            std::tie(is.azimuth, is.elevation) = *o.view;
        }
        if (o.size) {
            std::tie(is.panel_width, is.panel_height) = *o.size;
        }
        is.shading = o.shading;
        is.bins = o.bins;
        is.base_name = s.base;
        is.other_name = s.other;
        pictures = write_images(reg, r, is).size();
    }
    if (!o.quiet) {
        out << "base:  " << s.base << " (" << r.report["inputs"]["base"]["vertices"]
            << " vertices, " << r.report["inputs"]["base"]["faces"] << " faces)\n"
            << "other: " << s.other << " (" << r.report["inputs"]["other"]["vertices"]
            << " vertices, " << r.report["inputs"]["other"]["faces"] << " faces)\n"
            << format_report(r.report);
        if (!o.images.empty()) {
            out << "images: " << pictures << " files in " << o.images << "\n";
        }
    }
    return Success;
}

int cmd_render(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 1, "one MESH");
    if (o.output.empty()) {
        throw UsageError("render needs -o OUT.png");
    }
    RenderSettings s;
    s.mesh = o.args[0];
    s.field = o.field;
    s.from = o.from;
    s.mapping = o.mapping;
    s.overrides = o.overrides;
    if (o.view) {
        std::tie(s.azimuth, s.elevation) = *o.view;
    }
    if (o.size) {
        std::tie(s.width, s.height) = *o.size;
    }
    s.shading = o.shading;
    s.output = o.output;
    run_render(reg, s);
    if (!o.quiet) {
        out << "wrote " << s.output << "\n";
    }
    return Success;
}

int cmd_simplify(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 2, "IN and OUT");
    if (o.method.empty()) {
        throw UsageError("simplify needs --method ID (see meshdiff plugins)");
    }
    if (!o.target) {
        throw UsageError("simplify needs one of --faces N, --ratio R or --max-error E");
    }
    // The writer is found before the work starts, so a bad OUT extension fails fast.
    reg.writer_for(o.args[1]);
    Progress progress = make_progress(o);
    const TriangleMesh input = load_mesh(reg, o.args[0], o.overrides, progress, o.threads);
    const SimplifyRun run =
        run_simplify(reg, input, o.args[0], o.method, *o.target, o.overrides, progress);
    save_mesh(reg, run.result.mesh, o.args[1], o.overrides);
    if (!o.report.empty()) {
        write_file_atomic(o.report, run.summary.dump(2) + "\n");
    }
    out << format_simplify_line(run.summary) << "\n";
    if (!o.quiet) {
        for (const auto& w : run.result.warnings) {
            out << "warning: " << w << "\n";
        }
    }
    return Success;
}

int cmd_study(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 1, "one SPEC.json");
    if (o.out_dir.empty()) {
        throw UsageError("study needs --out DIR");
    }
    const fs::path spec_path = o.args[0];
    const StudySpec spec = parse_study_spec(read_file(spec_path), spec_path, reg);
    const StudyOutput r = run_study(reg, spec, o.out_dir, o.threads, o.quiet, std::cerr);
    std::size_t cached = 0;
    for (const auto& row : r.rows) {
        cached += row.simplify_cached && row.compare_cached ? 1 : 0;
    }
    out << "study " << spec.name << ": " << r.rows.size() << " combinations (" << cached
        << " from the cache), " << r.files.size() << " files in " << o.out_dir << "\n"
        << "  " << (fs::path(o.out_dir) / "index.html").string() << "\n"
        << "  " << (fs::path(o.out_dir) / "tables.md").string() << "\n"
        << "  " << (fs::path(o.out_dir) / "results.csv").string() << "\n";
    if (!o.quiet) {
        for (const auto& row : r.rows) {
            for (const auto& w : row.warnings) {
                out << "warning: " << row.dataset << " / " << row.method << " / " << row.level
                    << ": " << w << "\n";
            }
        }
    }
    return Success;
}

//! The demo's study: the paper's Table 3 case (an isosurface reduced to about 5.9k triangles)
//! on the built-in isosurface, every simplifier that is installed, every metric, with figures.
StudySpec demo_spec(const Registry& reg, bool quick)
{
    StudySpec spec;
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

int cmd_demo(Registry& reg, const Options& o, std::ostream& out)
{
    expect_args(o, 0, "no arguments");
    const fs::path dir = o.out_dir.empty() ? fs::path("meshdiff-demo") : fs::path(o.out_dir);
    StudySpec spec = demo_spec(reg, o.quick);
    // --set applies to the demo's metrics and simplifiers alike.
    spec.metric_params = o.overrides;
    for (auto& m : spec.methods) {
        m.params = o.overrides;
    }
    out << spec.name << "\n" << spec.description << "\n\n";
    const TriangleMesh iso = load_mesh(reg, "gen:isosurface", o.overrides);
    out << "$ meshdiff info gen:isosurface\n"
        << format_summary(mesh_summary(reg, iso, "gen:isosurface"));
    out << "\n$ meshdiff study (" << spec.methods.size() << " methods) --out " << dir.string()
        << "\n";
    const StudyOutput r = run_study(reg, spec, dir, o.threads, o.quiet, std::cerr);
    out << "\n" << study_tables_markdown(spec, r.rows);
    out << "wrote " << r.files.size() << " files to " << dir.string() << ": open "
        << (dir / "index.html").string() << "\n";
    return Success;
}

//! The component kinds a command uses, so that plugins of other kinds are not even loaded
//! (empty: every kind). --set on a component of another kind adds that kind; on a short name,
//! whose kind is unknown, every kind loads.
std::vector<ComponentKind> kinds_for(const Options& o)
{
    using K = ComponentKind;
    std::vector<K> kinds;
    if (o.command == "info") {
        kinds = {K::Reader, K::Writer, K::Metric};
    } else if (o.command == "compare") {
        kinds = {K::Reader, K::Writer, K::Metric};
        if (!o.images.empty()) {
            kinds.push_back(K::Mapping);
        }
    } else if (o.command == "render") {
        kinds = {K::Reader, K::Writer, K::Mapping};
    } else if (o.command == "simplify") {
        kinds = {K::Reader, K::Writer, K::Metric, K::Simplifier};
    } else {
        return {};  // plugins, study, demo
    }
    for (const auto& [key, value] : o.overrides) {
        // key is ID.param; a short ID ("quadric.schedule") may name any kind.
        const std::optional<K> kind = kind_of_id(key);
        if (!kind) {
            return {};
        }
        if (std::find(kinds.begin(), kinds.end(), *kind) == kinds.end()) {
            kinds.push_back(*kind);
        }
    }
    return kinds;
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    try {
        const auto parsed = parse(args, out);
        if (!parsed) {
            return Success;
        }
        const Options& o = *parsed;
        using Command = int (*)(Registry&, const Options&, std::ostream&);
        const std::vector<std::pair<std::string, Command>> commands = {
            {"plugins", cmd_plugins},   {"info", cmd_info},   {"compare", cmd_compare},
            {"simplify", cmd_simplify}, {"study", cmd_study}, {"render", cmd_render},
            {"demo", cmd_demo}};
        Command cmd = nullptr;
        for (const auto& [name, fn] : commands) {
            if (name == o.command) {
                cmd = fn;
            }
        }
        if (!cmd) {
            throw UsageError("unknown command '" + o.command + "'");
        }
        Registry reg;
        std::vector<fs::path> extra(o.plugin_dirs.begin(), o.plugin_dirs.end());
        const std::vector<ComponentKind> kinds = kinds_for(o);
        for (const auto& dir : Registry::default_plugin_dirs(extra)) {
            reg.load_directory(dir, kinds);
        }
        for (const auto& d : o.plugin_dirs) {
            if (!fs::is_directory(d)) {
                throw UsageError("--plugin-dir " + d + ": no such folder");
            }
        }
        if (!o.quiet || o.command == "plugins") {
            for (const auto& e : reg.load_errors()) {
                err << "meshdiff: warning: plugin " << e.path << ": " << e.reason << "\n";
            }
        }
        check_overrides(reg, o.overrides);
        return cmd(reg, o, out);
    } catch (const UsageError& e) {
        err << "meshdiff: " << e.what() << " (see meshdiff --help)\n";
        return Usage;
    } catch (const Cancelled&) {
        err << "meshdiff: cancelled\n";
        return Failure;
    } catch (const std::exception& e) {
        err << "meshdiff: error: " << e.what() << "\n";
        return Failure;
    }
}

}  // namespace meshdiff::cli

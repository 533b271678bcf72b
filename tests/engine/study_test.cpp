// SPDX-License-Identifier: MIT
// `meshdiff study`: spec validation, the run and its cache, the tables and the page.
#include "meshdiff/engine/study.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "cli_run.h"
#include "meshdiff/registry.h"
#include "meshdiff/engine/plot.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

Registry& registry()
{
    static Registry reg;
    static bool loaded = [] {
        reg.load_directory(test::plugin_dir());
        return true;
    }();
    (void)loaded;
    return reg;
}

//! The message parse_study_spec throws for `text`.
std::string spec_error(const std::string& text)
{
    return test::error_message<InvalidInputError>(
        [&] { engine::parse_study_spec(text, "/tmp/spec.json", registry()); });
}

const char* small_spec = R"({
  "name": "small",
  "seed": 3,
  "datasets": [{"name": "sphere", "mesh": "gen:icosphere?subdivisions=3"}],
  "methods": ["quadric", {"id": "meshoptimizer", "label": "meshopt"}],
  "levels": [{"faces": 400}, {"ratio": 0.1}],
  "metrics": ["distance", "hausdorff", "area_volume"],
  "images": false
})";

std::vector<std::vector<std::string>> read_csv(const std::string& text)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                cells.push_back(cell);
                cell.clear();
            } else {
                cell += c;
            }
        }
        cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace

TEST(StudySpec, MalformedJsonNamesLineAndColumn)
{
    const std::string m = spec_error("{\n  \"name\": \"x\",\n  oops\n}");
    EXPECT_NE(m.find("/tmp/spec.json:3:"), std::string::npos) << m;
}

TEST(StudySpec, BadEntriesNameTheirJsonPath)
{
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": ["quadric"], "levels": [{"faces": 10}], "colour": 1})")
            .find("$.colour: unknown key"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": ["quadric", "nosuch"], "levels": [{"faces": 10}]})")
            .find("$.methods[1]: no simplifier 'nosuch'"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": [{"id": "quadric", "params": {"bogus": 1}}], "levels": [{"faces": 10}]})")
            .find("$.methods[0].params.bogus"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": ["quadric"], "levels": [{"faces": 10, "ratio": 0.5}]})")
            .find("$.levels[0]: give exactly one"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": ["quadric"], "levels": [{"ratio": 1.5}]})")
            .find("$.levels[0].ratio"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["no/such/mesh.off"], "methods": ["quadric"], "levels": [{"faces": 10}]})")
            .find("$.datasets[0]: mesh 'no/such/mesh.off' not found"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "metrics": ["nosuch"], "methods": ["quadric"], "levels": [{"faces": 10}]})")
            .find("$.metrics[0]: no metric 'nosuch'"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "precomputed": [{"dataset": "cow", "mesh": "gen:cube"}]})")
            .find("$.precomputed[0].dataset: no dataset named 'cow'"),
        std::string::npos);
    EXPECT_NE(
        spec_error(
            R"({"datasets": ["gen:cube"], "methods": ["quadric", "quadric"], "levels": [{"faces": 10}]})")
            .find("$.methods[1]: method label 'quadric' repeated"),
        std::string::npos);
    EXPECT_NE(spec_error(R"([1, 2])").find("$: a study spec is a JSON object"), std::string::npos);
}

TEST(StudySpec, FigureRangesAreOneRuleOrRulesByFieldAndMetric)
{
    const std::string head =
        R"({"datasets": ["gen:cube"], "methods": ["quadric"], "levels": [{"faces": 10}], )";
    auto parse = [&](const std::string& images) {
        return engine::parse_study_spec(head + R"("images": )" + images + "}", "/tmp/s.json",
                                        registry());
    };
    EXPECT_EQ(parse("{}").images.range, "clip:99");  // the default
    EXPECT_EQ(parse(R"({"range": "data"})").images.range, "data");
    const auto spec = parse(R"({"range": {"distance": "clip:95", "*": "percentile:1"}})");
    EXPECT_EQ(spec.images.range, "percentile:1");
    EXPECT_EQ(spec.images.ranges.at("distance"), "clip:95");
    const std::string bad = spec_error(head + R"("images": {"range": "max"}})");
    EXPECT_NE(bad.find("$.images.range: range 'max': unknown rule"), std::string::npos) << bad;
    EXPECT_NE(spec_error(head + R"("images": {"range": {"distance": "clip:40"}}})")
                  .find("$.images.range.distance"),
              std::string::npos);
}

TEST(StudySpec, TheCommandLineSetsOnlyTheFiguresRange)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = dir / "s.json";
    write_file_atomic(spec, small_spec);
    // --set of anything but the figures' range would change nothing (parameters make the cache
    // keys, and live in the spec): refused instead of ignored.
    auto r = test::run_cli({"study", spec.string(), "--out", (dir / "out").string(), "--set",
                            "quadric.schedule=heap"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("a study takes its parameters from its spec"), std::string::npos) << r.err;
    r = test::run_cli({"study", spec.string(), "--out", (dir / "out").string(), "--set",
                       "rainbow.range=fixed:2,1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("fixed:LO,HI needs"), std::string::npos) << r.err;
    r = test::run_cli({"study", spec.string(), "--out", (dir / "out").string(), "--set",
                       "rainbow.range=data", "--quiet"});
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST(StudySpec, ShippedExamplesParse)
{
    if (test::shared_data_dir().empty()) {
        GTEST_SKIP() << "real meshes not found (set MESHDIFF_DATA)";
    }
    setenv("MESHDIFF_DATA", test::shared_data_dir().c_str(), 1);
    for (const char* name :
         {"paper-cow.json", "paper-foot.json", "paper-isosurface.json", "bunny-lod.json"}) {
        const fs::path p = fs::path(MESHDIFF_TEST_SOURCE_DIR) / "examples" / name;
        EXPECT_NO_THROW(engine::parse_study_spec(test::read_bytes(p), p, registry())) << name;
    }
}

TEST(Study, RunsEveryCombinationAndCachesThem)
{
    const fs::path dir = test::temp_dir();
    const engine::StudySpec spec =
        engine::parse_study_spec(small_spec, dir / "spec.json", registry());
    std::ostringstream log;
    const engine::StudyOutput first =
        engine::run_study(registry(), spec, dir / "out", 0, false, log);
    ASSERT_EQ(first.rows.size(), 4u);
    EXPECT_NE(log.str().find("study: 4/4 combinations done"), std::string::npos) << log.str();
    for (const auto& r : first.rows) {
        EXPECT_FALSE(r.simplify_cached);
        EXPECT_FALSE(r.compare_cached);
        // The row's counts are those of the mesh in the cache.
        const TriangleMesh m = load_mesh(registry(), r.mesh_path.string());
        EXPECT_EQ(r.faces, m.n_faces());
        EXPECT_EQ(r.report.other.faces, m.n_faces());
        EXPECT_EQ(r.report.base.faces, 1280u);
    }
    EXPECT_EQ(first.rows[0].method, "quadric");
    EXPECT_EQ(first.rows[1].method, "meshopt");
    EXPECT_EQ(first.rows[2].level, "ratio 0.1");

    const engine::StudyOutput again =
        engine::run_study(registry(), spec, dir / "out", 0, true, log);
    for (std::size_t i = 0; i < again.rows.size(); ++i) {
        EXPECT_TRUE(again.rows[i].simplify_cached);
        EXPECT_TRUE(again.rows[i].compare_cached);
        EXPECT_EQ(engine::to_json(again.rows[i].report), engine::to_json(first.rows[i].report));
    }

    // An edit (one more level) recomputes only the new combinations.
    nlohmann::json edited = nlohmann::json::parse(small_spec);
    edited["levels"].push_back({{"faces", 200}});
    const engine::StudySpec spec2 =
        engine::parse_study_spec(edited.dump(), dir / "spec.json", registry());
    const engine::StudyOutput third =
        engine::run_study(registry(), spec2, dir / "out", 0, true, log);
    ASSERT_EQ(third.rows.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(third.rows[i].simplify_cached, i < 4) << i;
    }
}

TEST(Study, CsvAndTablesCarryTheReportNumbers)
{
    const fs::path dir = test::temp_dir();
    const engine::StudySpec spec =
        engine::parse_study_spec(small_spec, dir / "spec.json", registry());
    std::ostringstream log;
    const engine::StudyOutput out = engine::run_study(registry(), spec, dir / "out", 1, true, log);
    const auto csv = read_csv(test::read_bytes(dir / "out" / "results.csv"));
    ASSERT_EQ(csv.size(), 5u);
    const auto& header = csv[0];
    auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    };
    for (std::size_t i = 0; i < out.rows.size(); ++i) {
        const auto& r = out.rows[i];
        const auto& cells = csv[i + 1];
        EXPECT_EQ(cells[column("method")], r.method);
        EXPECT_EQ(std::stoul(cells[column("faces")]), r.faces);
        EXPECT_DOUBLE_EQ(std::stod(cells[column("distance.field.max")]),
                         *r.report.metric("distance")->value("field.max"));
        EXPECT_DOUBLE_EQ(std::stod(cells[column("hausdorff.symmetric.upper")]),
                         *r.report.metric("hausdorff")->value("symmetric.upper"));
        EXPECT_DOUBLE_EQ(std::stod(cells[column("area_volume.area.change_pct")]),
                         *r.report.metric("area_volume")->value("area.change_pct"));
    }
    const std::string md = test::read_bytes(dir / "out" / "tables.md");
    EXPECT_NE(md.find("sphere, 400 faces: metrics per method (Tables 1 and 3)"), std::string::npos);
    EXPECT_NE(md.find("area and volume (Table 2)"), std::string::npos);
    EXPECT_NE(md.find("| meshopt |"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "out" / "plots" / "sphere_error_faces.png"));
    EXPECT_TRUE(fs::exists(dir / "out" / "plots" / "sphere_error_faces.svg"));
    EXPECT_TRUE(fs::exists(dir / "out" / "index.html"));
}

TEST(Plot, AxesAreDecadesOnLogAndRoundStepsOnLinear)
{
    const engine::PlotAxis log = engine::plot_axis({0.002, 0.3}, true);
    EXPECT_DOUBLE_EQ(log.lo, -3);
    EXPECT_DOUBLE_EQ(log.hi, 0);
    EXPECT_EQ(log.ticks.size(), 4u);
    const engine::PlotAxis lin = engine::plot_axis({0.13, 0.91}, false);
    EXPECT_LE(lin.lo, 0.13);
    EXPECT_GE(lin.hi, 0.91);
    ASSERT_GE(lin.ticks.size(), 2u);
    EXPECT_NEAR(lin.ticks[1] - lin.ticks[0], 0.2, 1e-12);
    const engine::PlotAxis bad = engine::plot_axis({-1, 0}, true);
    EXPECT_TRUE(bad.ticks.empty());
}

TEST(Plot, SvgNamesEverySeries)
{
    engine::Plot p;
    p.title = "t";
    p.series = {{"alpha", {{1, 1}, {10, 0.1}}}, {"beta & co", {{2, 2}}}};
    p.log_x = p.log_y = true;
    const std::string svg = engine::plot_svg(p);
    EXPECT_NE(svg.find(">alpha</text>"), std::string::npos);
    EXPECT_NE(svg.find(">beta &amp; co</text>"), std::string::npos);
    EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

TEST(StudyPage, RendersInHeadlessChromiumWithEveryImageLoaded)
{
    const char* candidates[] = {"/usr/bin/chromium", "/usr/bin/chromium-browser"};
    std::string chromium;
    for (const char* c : candidates) {
        if (fs::exists(c))
            chromium = c;
    }
    if (chromium.empty()) {
        GTEST_SKIP() << "chromium not installed (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    nlohmann::json spec_json = nlohmann::json::parse(small_spec);
    spec_json["images"] = {{"size", {320, 260}}};
    spec_json["levels"] = nlohmann::json::array({{{"faces", 400}}});
    const engine::StudySpec spec =
        engine::parse_study_spec(spec_json.dump(), dir / "s.json", registry());
    std::ostringstream log;
    engine::run_study(registry(), spec, dir / "out", 0, true, log);
    const fs::path dom = dir / "dom.html";
    const std::string cmd =
        chromium +
        " --headless --no-sandbox --disable-gpu --allow-file-access-from-files "
        "--window-size=1400,1000 --virtual-time-budget=5000 --dump-dom file://" +
        (dir / "out" / "index.html").string() + " > " + dom.string() + " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const std::string html = test::read_bytes(dom);
    const auto at = html.find("data-images-loaded=\"");
    ASSERT_NE(at, std::string::npos) << "page did not finish loading";
    const std::string value = html.substr(at + 20, html.find('"', at + 20) - at - 20);
    const auto slash = value.find('/');
    ASSERT_NE(slash, std::string::npos) << value;
    EXPECT_EQ(value.substr(0, slash), value.substr(slash + 1)) << "images loaded: " << value;
    EXPECT_GE(std::stoi(value.substr(slash + 1)), 4) << value;
    // The layout: grids of per-method panels that enlarge on click, one histogram per field
    // with every method on one axis, the error plots with their dataset, sortable tables, and
    // file names in folders without doubled underscores.
    EXPECT_NE(html.find("class=\"grid\""), std::string::npos);
    EXPECT_NE(html.find("class=\"zoom\""), std::string::npos);
    EXPECT_NE(html.find("figures/sphere/400-faces/distance/quadric.png"), std::string::npos);
    EXPECT_NE(html.find("figures/sphere/400-faces/distance_histogram.png"), std::string::npos);
    EXPECT_EQ(html.find("_quadric_histogram"), std::string::npos);  // no per-method histograms
    EXPECT_LT(html.find("sphere: error against face count and time"),
              html.find("plots/sphere_error_faces.png"));
    EXPECT_NE(html.find("localeCompare"), std::string::npos);
    for (const auto& e : fs::recursive_directory_iterator(dir / "out" / "figures")) {
        EXPECT_EQ(e.path().filename().string().find("__"), std::string::npos) << e.path();
    }
}

TEST(Study, NumbersMatchASeparateCompareRun)
{
    const fs::path dir = test::temp_dir();
    const engine::StudySpec spec =
        engine::parse_study_spec(small_spec, dir / "spec.json", registry());
    std::ostringstream log;
    const engine::StudyOutput out = engine::run_study(registry(), spec, dir / "out", 0, true, log);
    for (const engine::StudyRow& row : out.rows) {
        const fs::path report = dir / "r.json";
        std::ostringstream o, e;
        ASSERT_EQ(
            cli::run({"compare", "gen:icosphere?subdivisions=3", row.mesh_path.string(),
                      "--metrics", "distance,hausdorff,area_volume", "--seed", "3", "--report",
                      report.string(), "--quiet", "--plugin-dir", test::plugin_dir().string()},
                     o, e),
            0)
            << e.str();
        const auto separate = nlohmann::ordered_json::parse(test::read_bytes(report));
        EXPECT_EQ(separate["metrics"], engine::to_json(row.report)["metrics"])
            << row.method << " " << row.level;
    }
}

TEST(Study, AFailedRunKeepsEveryFinishedCombination)
{
    const fs::path dir = test::temp_dir();
    const fs::path late = dir / "late.off";
    {
        std::ofstream(late) << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // truncated: fails to load
    }
    nlohmann::json j = nlohmann::json::parse(small_spec);
    j["precomputed"] = {{{"dataset", "sphere"}, {"method", "late"}, {"mesh", late.string()}}};
    const engine::StudySpec spec =
        engine::parse_study_spec(j.dump(), dir / "spec.json", registry());
    std::ostringstream log;
    // One thread: the four method combinations finish before the precomputed one fails.
    EXPECT_THROW(engine::run_study(registry(), spec, dir / "out", 1, true, log), IOError);
    {
        std::ofstream(late) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    }
    const engine::StudyOutput again =
        engine::run_study(registry(), spec, dir / "out", 1, true, log);
    ASSERT_EQ(again.rows.size(), 5u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_TRUE(again.rows[i].simplify_cached) << i;
        EXPECT_TRUE(again.rows[i].compare_cached) << i;
    }
    EXPECT_FALSE(again.rows[4].compare_cached);
}

TEST(Demo, QuickRunWritesTheStudyAndPrintsItsTable)
{
    const fs::path dir = test::temp_dir() / "demo";
    std::ostringstream out, err;
    ASSERT_EQ(cli::run({"demo", "--quick", "--quiet", "--out", dir.string(), "--plugin-dir",
                        test::plugin_dir().string()},
                       out, err),
              0)
        << err.str();
    EXPECT_NE(out.str().find("metrics per method (Tables 1 and 3)"), std::string::npos);
    EXPECT_NE(out.str().find((dir / "index.html").string()), std::string::npos);
    for (const char* f : {"index.html", "results.csv", "tables.md"}) {
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    }
    // One row per installed simplifier.
    const auto csv = read_csv(test::read_bytes(dir / "results.csv"));
    EXPECT_EQ(csv.size(), 1 + registry().components(ComponentKind::Simplifier).size());
}

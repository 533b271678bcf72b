// SPDX-License-Identifier: MIT
// `meshdiff compare` end to end: report keys of DESIGN §4, CSV, fields PLY, both directions.
#include "meshdiff/engine/compare.h"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/shapes.h"
#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;
using json = nlohmann::json;

namespace {

const char* stats_keys[] = {"count",    "min",       "max",      "mean", "rms",
                            "stddev",   "median",    "p95",      "p99",  "area_weighted_mean",
                            "overflow", "nonfinite", "histogram"};

void expect_stats(const json& s, const std::string& where)
{
    ASSERT_TRUE(s.is_object()) << where;
    for (const char* k : stats_keys) {
        EXPECT_TRUE(s.contains(k)) << where << " lacks " << k;
    }
    EXPECT_EQ(s["histogram"]["edges"].size(), s["histogram"]["counts"].size() + 1) << where;
}

json compare_json(const std::vector<std::string>& extra)
{
    const auto dir = test::temp_dir();
    std::vector<std::string> args = {
        "compare",  "gen:icosphere?subdivisions=3", "gen:icosphere?subdivisions=2&radius=1.02",
        "--report", (dir / "r.json").string(),      "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(test::read_bytes(dir / "r.json"));
}

}  // namespace

TEST(Compare, ReportHasTheKeysOfDesign)
{
    const json j = compare_json({"--seed", "11"});
    EXPECT_EQ(j["tool"]["name"], "meshdiff");
    for (const char* side : {"base", "other"}) {
        for (const char* k :
             {"path", "vertices", "faces", "edges", "components", "boundary_loops",
              "euler_characteristic", "genus", "non_manifold_edges", "non_manifold_vertices",
              "degenerate_faces", "unreferenced_vertices", "area", "volume", "volume_paper",
              "bbox_min", "bbox_max", "bbox_diagonal"}) {
            EXPECT_TRUE(j["inputs"][side].contains(k)) << side << " lacks " << k;
        }
    }
    EXPECT_EQ(j["settings"]["seed"], 11);
    EXPECT_EQ(j["settings"]["params"]["metric.distance.mode"], "exact");
    const json& m = j["metrics"];
    expect_stats(m["distance"]["field"], "distance.field");
    expect_stats(m["distance"]["signed"], "distance.signed");
    EXPECT_TRUE(m["distance"]["normals_opposite"].is_number());
    for (const char* dir : {"base_to_other", "other_to_base", "symmetric"}) {
        EXPECT_LE(m["hausdorff"][dir]["lower"].get<double>(),
                  m["hausdorff"][dir]["upper"].get<double>());
    }
    for (const char* c : {"gaussian_curvature", "mean_curvature", "edge_curvature"}) {
        for (const char* k : {"base", "other", "difference"}) {
            expect_stats(m[c][k], std::string(c) + "." + k);
        }
    }
    for (const char* k : {"area", "volume", "volume_paper"}) {
        for (const char* c : {"base", "other", "change_pct"}) {
            EXPECT_TRUE(m["area_volume"][k][c].is_number()) << k << "." << c;
        }
    }
    for (const char* t : {"load", "index", "distance"}) {
        EXPECT_TRUE(j["timings_s"].contains(t)) << t;
    }
}

TEST(Compare, MeshAgainstItselfIsZeroEverywhere)
{
    const auto dir = test::temp_dir();
    const auto r = test::run_cli(
        {"compare", "gen:torus", "gen:torus", "--report", (dir / "r.json").string(), "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json m = json::parse(test::read_bytes(dir / "r.json"))["metrics"];
    EXPECT_EQ(m["distance"]["field"]["max"], 0.0);
    EXPECT_LE(m["hausdorff"]["symmetric"]["upper"].get<double>(),
              m["hausdorff"]["tolerance"].get<double>());
    for (const char* c : {"gaussian_curvature", "mean_curvature", "edge_curvature"}) {
        EXPECT_EQ(m[c]["difference"]["max"], 0.0) << c;
    }
    EXPECT_EQ(m["area_volume"]["volume"]["change_pct"], 0.0);
}

TEST(Compare, OnlySelectedMetricsAndBothDirections)
{
    const json j = compare_json({"--metrics", "distance,metric.hausdorff", "--both-directions"});
    EXPECT_EQ(j["settings"]["metrics"].size(), 2u);
    EXPECT_FALSE(j["metrics"].contains("gaussian_curvature"));
    expect_stats(j["metrics"]["reverse"]["distance"]["field"], "reverse.distance.field");
    // The reverse distance is measured from OTHER's vertices.
    EXPECT_EQ(j["metrics"]["reverse"]["distance"]["field"]["count"], 162);
    EXPECT_EQ(j["metrics"]["distance"]["field"]["count"], 642);
}

TEST(Compare, CsvAndFieldsCarryEveryVertexField)
{
    const auto dir = test::temp_dir();
    const auto r =
        test::run_cli({"compare", "gen:icosphere?subdivisions=2", "gen:icosphere?subdivisions=1",
                       "--metrics", "distance,gaussian_curvature", "--csv",
                       (dir / "r.csv").string(), "--fields", (dir / "r.ply").string(), "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = test::read_bytes(dir / "r.csv");
    const std::string header = csv.substr(0, csv.find('\n'));
    EXPECT_EQ(header.rfind("vertex,x,y,z,distance,signed_distance,gaussian_curvature_base,"
                           "gaussian_curvature_other,gaussian_curvature_difference",
                           0),
              0u)
        << header;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 163);
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const TriangleMesh m = load_mesh(reg, (dir / "r.ply").string());
    EXPECT_EQ(m.n_vertices(), 162u);
    ASSERT_NE(m.vertex_field("distance"), nullptr);
    ASSERT_NE(m.vertex_field("gaussian_curvature_difference"), nullptr);
}

TEST(Compare, ErrorsAreOneLineWithStatusOne)
{
    auto r = test::run_cli({"compare", "gen:torus", "/no/such.off"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    r = test::run_cli({"compare", "gen:torus", "gen:torus", "--metrics", "nosuch"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no metric 'nosuch'"), std::string::npos);
    EXPECT_EQ(test::run_cli({"compare", "gen:torus"}).status, 2);
    r = test::run_cli({"compare", "gen:torus", "gen:torus", "--set", "distance.mode=fast"});
    EXPECT_EQ(r.status, 1);
}

TEST(Compare, SeedMakesMonteCarloReproducible)
{
    const std::vector<std::string> mc = {"--metrics", "distance",
                                         "--set",     "distance.mode=montecarlo",
                                         "--set",     "distance.samples=2000"};
    auto with = [&](const char* seed) {
        auto args = mc;
        args.push_back("--seed");
        args.push_back(seed);
        return compare_json(args)["metrics"]["distance"];
    };
    EXPECT_EQ(with("5"), with("5"));
    EXPECT_NE(with("5")["field"]["mean"], with("6")["field"]["mean"]);
    EXPECT_EQ(with("5")["samples"], 2000);
}

TEST(Compare, RealMultiresolutionPairGivesSensibleNumbers)
{
    MESHDIFF_REQUIRE_DATA("bun_zipper_res3.ply");
    const auto base = data_path_;
    const auto other = test::shared_data_dir() / "bun_zipper_res4.ply";
    const auto dir = test::temp_dir();
    const auto r = test::run_cli({"compare", base.string(), other.string(), "--report",
                                  (dir / "r.json").string(), "--both-directions", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(test::read_bytes(dir / "r.json"));
    const double diag = j["inputs"]["base"]["bbox_diagonal"];
    const json& m = j["metrics"];
    EXPECT_GT(m["distance"]["field"]["mean"].get<double>(), 0);
    EXPECT_LT(m["distance"]["field"]["max"].get<double>(), 0.05 * diag);
    EXPECT_GE(m["hausdorff"]["base_to_other"]["upper"].get<double>(),
              m["distance"]["field"]["max"].get<double>());
    EXPECT_EQ(m["distance"]["field"]["nonfinite"], 0);
    EXPECT_LT(std::abs(m["area_volume"]["area"]["change_pct"].get<double>()), 5);
}

TEST(Compare, InputSummariesEqualThoseOfInfoWhetherOrNotTheirMetricsRan)
{
    // The summaries reuse metric.topology's and metric.area_volume's numbers when the run has
    // them; `info` computes its own. A torus (genus 1) against a sphere catches swapped sides.
    const std::string base = "gen:torus?major=1&minor=0.3";
    const std::string other = "gen:icosphere?subdivisions=2";
    const auto dir = test::temp_dir();
    auto info = [&](const std::string& mesh) {
        const auto r = test::run_cli({"info", mesh, "--json", "--quiet"});
        EXPECT_EQ(r.status, 0) << r.err;
        return json::parse(r.out);
    };
    const json expected[2] = {info(base), info(other)};
    for (const std::string metrics : {"", "distance"}) {
        std::vector<std::string> args = {
            "compare", base, other, "--report", (dir / "s.json").string(), "--quiet"};
        if (!metrics.empty()) {
            args.insert(args.end(), {"--metrics", metrics});
        }
        const auto r = test::run_cli(args);
        ASSERT_EQ(r.status, 0) << r.err;
        const json j = json::parse(test::read_bytes(dir / "s.json"));
        int i = 0;
        for (const char* side : {"base", "other"}) {
            for (const char* k :
                 {"edges", "components", "boundary_loops", "euler_characteristic", "genus",
                  "non_manifold_edges", "non_manifold_vertices", "degenerate_faces",
                  "unreferenced_vertices", "area", "volume", "volume_paper"}) {
                EXPECT_EQ(j["inputs"][side][k], expected[i][k])
                    << metrics << " " << side << " " << k;
            }
            ++i;
        }
        EXPECT_EQ(j["inputs"]["base"]["genus"], 1);
        EXPECT_EQ(j["inputs"]["other"]["genus"], 0);
    }
}

TEST(Compare, StatisticsOverNoValuesAreNull)
{
    const auto j = engine::to_json(Stats{});
    EXPECT_EQ(j["count"], 0);
    for (const char* k :
         {"min", "max", "mean", "rms", "stddev", "median", "p95", "p99", "area_weighted_mean"}) {
        EXPECT_TRUE(j[k].is_null()) << k;
    }
    // Every value overflowed: count 0, and no 0 posing as a mean.
    const auto all_over = engine::to_json(summarize({1e20, -1e20}, {}, 1e10));
    EXPECT_EQ(all_over["overflow"], 2);
    EXPECT_TRUE(all_over["mean"].is_null());
    EXPECT_TRUE(all_over["max"].is_null());
}

TEST(Compare, OverflowThresholdIsOneSettingOfTheRun)
{
    // MAX below every positive distance: each such value is overflowed, and the setting is
    // reported.
    const json j =
        compare_json({"--metrics", "distance,mean_curvature", "--overflow-threshold", "1e-9"});
    EXPECT_EQ(j["settings"]["overflow_threshold"], 1e-9);
    const json& d = j["metrics"]["distance"]["field"];
    EXPECT_GT(d["overflow"].get<long>(), 600);
    EXPECT_EQ(d["overflow"].get<long>() + d["count"].get<long>(), 642);
    // The curvature differences see the same MAX: every curvature of a sphere exceeds it.
    const json& h = j["metrics"]["mean_curvature"]["difference"];
    EXPECT_EQ(h["count"], 0) << h.dump();
    EXPECT_TRUE(h["mean"].is_null());
    const auto bad = test::run_cli(
        {"compare", "gen:icosphere", "gen:icosphere", "--overflow-threshold", "-1", "--quiet"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--overflow-threshold"), std::string::npos) << bad.err;
}

TEST(Compare, StatsExcludeKeepsBoundaryVerticesOutAndCountsThem)
{
    // A plane grid against the same grid lifted at its rim only: every distance is 0 inside
    // and 0.5 on the boundary. Excluding the boundary leaves the inside's zeros.
    const TriangleMesh base = shapes::plane_grid(6, 6, 1.0);
    TriangleMesh other = base;
    std::size_t rim = 0;
    for (Vec3& p : other.positions) {
        if (p.x == 0 || p.x == 1 || p.y == 0 || p.y == 1) {
            p.z += 0.5;
            ++rim;
        }
    }
    Registry reg;
    reg.load_directory(test::plugin_dir());
    engine::CompareSettings s;
    s.base = "grid";
    s.other = "lifted";
    s.metrics = {"distance"};
    const auto all = engine::compare_meshes(reg, base, other, s).report;
    s.stats_exclude = engine::stats_exclude_bits({"boundary"});
    const auto inside = engine::compare_meshes(reg, base, other, s).report;
    const Stats* a = all.metric("distance")->find_stats("field");
    const Stats* b = inside.metric("distance")->find_stats("field");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->count, base.n_vertices());
    EXPECT_EQ(b->count, base.n_vertices() - rim);
    EXPECT_GT(a->max, 0.1);
    EXPECT_EQ(b->max, 0.0);
    EXPECT_EQ(inside.settings.stats_excluded_base, rim);
    const json j = engine::to_json(inside);
    EXPECT_EQ(j["settings"]["stats_exclude"], json::array({"boundary"}));
    EXPECT_EQ(j["settings"]["stats_excluded_vertices"]["base"], rim);
    EXPECT_EQ(engine::to_json(engine::report_from_json(engine::to_json(inside))),
              engine::to_json(inside));
    EXPECT_THROW(engine::stats_exclude_bits({"corner"}), InvalidInputError);
    // The CLI names the bad value and exits 2.
    const auto bad = test::run_cli({"compare", "gen:icosphere", "gen:icosphere", "--stats-exclude",
                                    "boundary,corner", "--quiet"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("corner"), std::string::npos) << bad.err;
}

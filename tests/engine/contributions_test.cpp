// SPDX-License-Identifier: MIT
// What metrics declare reaches every front end with no change to it: a metric plugin built only
// for the tests (tests/fixtures/metric) appears in the report, the console summary, the study's
// tables, and is scheduled by its declared memory; the built-in metrics keep their tables.
#include "meshdiff/engine/compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "meshdiff/engine/study.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

Registry& registry()
{
    static Registry reg;
    static const bool loaded = [] {
        reg.load_directory(test::plugin_dir());
        reg.load_directory(test::fixture_metric_dir());
        return true;
    }();
    (void)loaded;
    return reg;
}

engine::CompareOutput compare_spheres(const std::vector<std::string>& metrics,
                                      const ParamOverrides& overrides = {})
{
    engine::CompareSettings s;
    s.base = "fine";
    s.other = "coarse";
    s.metrics = metrics;
    s.overrides = overrides;
    return engine::compare_meshes(registry(), shapes::icosphere(1, 3), shapes::icosphere(1.02, 2),
                                  s);
}

//! tables.md of a study with one row: this report.
std::string tables_of(const engine::Report& report)
{
    engine::StudySpec spec;
    spec.name = "fixture";
    engine::StudyRow row;
    row.dataset = "sphere";
    row.method = "coarser";
    row.level = "l";
    row.report = report;
    return engine::study_tables_markdown(spec, {row});
}

}  // namespace

TEST(Contributions, FixtureMetricReachesReportSummaryAndTables)
{
    ASSERT_NE(registry().try_find(ComponentKind::Metric, "fixture_normal_deviation"), nullptr)
        << "fixture not built in " << test::fixture_metric_dir();
    const auto out = compare_spheres({"distance", "hausdorff", "fixture_normal_deviation"});
    const engine::MetricReport* m = out.report.metric("fixture_normal_deviation");
    ASSERT_NE(m, nullptr);
    ASSERT_NE(m->find_stats("deviation"), nullptr);
    const double mean = *m->value("deviation.mean");
    // Both spheres are round: their normals differ by a few degrees at most, never 0 on average.
    EXPECT_GT(mean, 0.01);
    EXPECT_LT(mean, 15);

    // The report (JSON at the edge).
    const auto j = engine::to_json(out.report);
    EXPECT_DOUBLE_EQ(j["metrics"]["fixture_normal_deviation"]["deviation"]["mean"].get<double>(),
                     mean);

    // The console summary prints its declared Stats line.
    const std::string summary = engine::format_report(out.report);
    EXPECT_NE(summary.find("fixture_normal_deviation.deviation: mean "), std::string::npos)
        << summary;
    EXPECT_NE(summary.find("hausdorff.symmetric.upper: "), std::string::npos) << summary;

    // The study's quality table has its declared columns, with its value.
    const std::string tables = tables_of(out.report);
    EXPECT_NE(tables.find("normal deviation avg (degrees)"), std::string::npos) << tables;
    EXPECT_NE(tables.find("normal deviation max (degrees)"), std::string::npos) << tables;
    EXPECT_NE(tables.find(engine::format_value(mean)), std::string::npos) << tables;
    EXPECT_NE(tables.find("Hausdorff (sym., upper)"), std::string::npos) << tables;
    // No Table 2 without a metric that declares measures.
    EXPECT_EQ(tables.find("(Table 2)"), std::string::npos) << tables;
}

TEST(Contributions, DeclarationsFollowTheParameters)
{
    const auto out = compare_spheres({"fixture_normal_deviation"},
                                     {{"fixture_normal_deviation.unit", "radians"}});
    const engine::MetricReport& m = *out.report.metric("fixture_normal_deviation");
    ASSERT_FALSE(m.declared.quality.empty());
    EXPECT_EQ(m.declared.quality.front().label, "normal deviation avg (radians)");
    const auto degrees = compare_spheres({"fixture_normal_deviation"});
    EXPECT_NEAR(*degrees.report.metric("fixture_normal_deviation")->value("deviation.mean"),
                *m.value("deviation.mean") * 180 / M_PI, 1e-9);
    // The mean curvature's columns name a non-standard normalisation.
    const auto paper =
        compare_spheres({"mean_curvature"}, {{"mean_curvature.normalization", "paper"}});
    EXPECT_EQ(paper.report.metric("mean_curvature")->declared.quality.front().label,
              "mean (paper scale) avg");
    EXPECT_EQ(compare_spheres({"mean_curvature"})
                  .report.metric("mean_curvature")
                  ->declared.quality.front()
                  .label,
              "mean avg");
}

TEST(Contributions, MeanCurvatureAtBothScalesGivesTheStandardAndThePaperFieldsBitForBit)
{
    const ParamOverrides both_scales{{"mean_curvature.normalization", "both"}};
    const auto both = compare_spheres({"mean_curvature"}, both_scales);
    const auto standard = compare_spheres({"mean_curvature"});
    const auto paper =
        compare_spheres({"mean_curvature"}, {{"mean_curvature.normalization", "paper"}});
    auto field = [](const engine::CompareOutput& out, const std::string& name) {
        for (const auto& f : out.vertex_fields) {
            if (f.name == name) {
                return f.values;
            }
        }
        ADD_FAILURE() << "no field " << name;
        return std::vector<double>{};
    };
    for (const char* part : {"base", "other", "difference"}) {
        const std::string name = std::string("mean_curvature_") + part;
        EXPECT_EQ(field(both, name), field(standard, name)) << name;
        EXPECT_EQ(field(both, name + "_paper"), field(paper, name)) << name;
    }
    // On the unit icosphere H = 1 (standard) and 1/3 (the paper's eq. 4 as printed), within
    // the discretisation error of 1280 faces.
    const auto* m = both.report.metric("mean_curvature");
    EXPECT_NEAR(*m->value("base.median"), 1.0, 0.02);
    EXPECT_NEAR(*m->value("base_paper.median"), 1.0 / 3, 0.02 / 3);
    const auto& q = m->declared.quality;
    ASSERT_EQ(q.size(), 4u);
    EXPECT_EQ(q[0].label, "mean (standard) avg");
    EXPECT_EQ(q[2].label, "mean (paper scale) avg");
    EXPECT_EQ(q[2].path, "difference_paper.mean");
    EXPECT_TRUE(m->reports(q[2].path));
    const std::string tables = tables_of(both.report);
    EXPECT_NE(tables.find("mean (paper scale) max"), std::string::npos) << tables;
}

TEST(Contributions, MeasuresMakeTableTwoAndInputSummariesComeFromDeclaringMetrics)
{
    const auto out = compare_spheres({"area_volume", "topology"});
    // The MeshSummary takes topology counts and area and volume from what the metrics declare.
    EXPECT_EQ(out.report.base.value("genus"), 0.0);
    EXPECT_EQ(out.report.base.value("components"), 1.0);
    const double area = *out.report.base.value("area");
    EXPECT_NEAR(area, 4 * M_PI, 0.1);  // icosphere of radius 1, 1280 faces
    EXPECT_EQ(area, *out.report.metric("area_volume")->value("area.base"));
    const std::string tables = tables_of(out.report);
    EXPECT_NE(tables.find("(Table 2)"), std::string::npos) << tables;
    EXPECT_NE(tables.find("volume (eq. 6) change %"), std::string::npos) << tables;
    EXPECT_NE(tables.find("| reference | " + engine::format_value(area) + " |"), std::string::npos)
        << tables;
}

TEST(Contributions, ReportReadBackFromJsonEqualsTheOriginal)
{
    const auto out = compare_spheres({});
    const auto j = engine::to_json(out.report);
    engine::Report back = engine::report_from_json(j);
    EXPECT_EQ(engine::to_json(back), j);
    // Declarations are not JSON; the engine restores them from the registry.
    EXPECT_TRUE(back.metric("distance")->declared.quality.empty());
    engine::declare_contributions(registry(), back, {});
    EXPECT_EQ(back.metric("distance")->declared.quality.size(),
              out.report.metric("distance")->declared.quality.size());
    EXPECT_EQ(engine::format_report(back), engine::format_report(out.report));
}

TEST(Contributions, StudyDrawsTheDeclaredFiguresOnly)
{
    const std::filesystem::path dir = test::temp_dir();
    const char* text = R"({
      "name": "figures",
      "datasets": [{"name": "sphere", "mesh": "gen:icosphere?subdivisions=3"}],
      "methods": ["quadric"],
      "levels": [{"faces": 400}],
      "metrics": ["distance", "hausdorff", "fixture_normal_deviation"],
      "images": {"size": [96, 80]}
    })";
    const engine::StudySpec spec = engine::parse_study_spec(text, dir / "s.json", registry());
    std::ostringstream log;
    const engine::StudyOutput out = engine::run_study(registry(), spec, dir / "out", 0, true, log);
    std::vector<std::string> pictures;
    for (const auto& f : out.files) {
        if (f.string().rfind("figures/", 0) == 0 && f.extension() == ".png") {
            pictures.push_back(f.filename().string());
        }
    }
    // A drawn field has its strip, figures/DATASET/LEVEL/FIELD.png.
    const auto drawn = [&](const std::string& field) {
        return std::find(pictures.begin(), pictures.end(), field + ".png") != pictures.end();
    };
    // distance and signed_distance (metric.distance), the fixture's field: declared.
    EXPECT_TRUE(drawn("distance"));
    EXPECT_TRUE(drawn("signed_distance"));
    EXPECT_TRUE(drawn("normal_deviation"));
    // hausdorff_face_upper is a face field and declared by nobody; no curvature ran.
    EXPECT_FALSE(drawn("hausdorff_face_upper"));
    for (const std::string& p : pictures) {
        EXPECT_EQ(p.find("curvature"), std::string::npos) << p;
    }
}

TEST(Contributions, InteractiveDefaultIsDeclaredByDistanceOnly)
{
    EXPECT_EQ(engine::interactive_default_metrics(registry(), {}),
              std::vector<std::string>{"metric.distance"});
}

TEST(Contributions, TablesKeepTheSpecOrderOfMethods)
{
    const auto out = compare_spheres({"distance"});
    engine::StudySpec spec;
    spec.name = "order";
    std::vector<engine::StudyRow> rows;
    // As a study lists them: per level, the methods in the spec's order (not alphabetical).
    for (const char* level : {"l1", "l2"}) {
        for (const char* method : {"zeta", "alpha", "mid"}) {
            engine::StudyRow row;
            row.dataset = "sphere";
            row.method = method;
            row.level = level;
            row.report = out.report;
            rows.push_back(row);
        }
    }
    const std::string tables = engine::study_tables_markdown(spec, rows);
    const auto section = tables.find("error against face count");
    ASSERT_NE(section, std::string::npos) << tables;
    const auto at = [&](const char* method) {
        return tables.find(std::string("| ") + method + " |", section);
    };
    EXPECT_LT(at("zeta"), at("alpha")) << tables;
    EXPECT_LT(at("alpha"), at("mid")) << tables;
}

TEST(Contributions, OverflowedMaximaPrintAsMaxWithTheirFraction)
{
    // MAX below every curvature of a sphere: every mean-curvature difference overflows, and the
    // table says so instead of printing a kept value (or nothing).
    const auto out = compare_spheres({"distance", "mean_curvature"});
    engine::CompareSettings s;
    s.base = "fine";
    s.other = "coarse";
    s.metrics = {"distance", "mean_curvature"};
    s.overflow_threshold = 1e-6;
    const auto over =
        engine::compare_meshes(registry(), shapes::icosphere(1, 3), shapes::icosphere(1.02, 2), s);
    const std::string plain = tables_of(out.report);
    const std::string marked = tables_of(over.report);
    EXPECT_EQ(plain.find("MAX ("), std::string::npos) << plain;
    EXPECT_NE(marked.find("MAX (≥ 1e-06; 100% overflowed)"), std::string::npos) << marked;
}

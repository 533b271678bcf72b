// SPDX-License-Identifier: MIT
#include "numbers_model.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;

TEST(NumbersModel, ShowsWhatEveryMetricDeclaresForTheGuiIncludingAFixturePlugin)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    reg.load_directory(test::fixture_metric_dir());
    engine::CompareSettings s;
    s.metrics = {"distance", "fixture_normal_deviation"};
    const auto out =
        engine::compare_meshes(reg, shapes::icosphere(1, 3), shapes::icosphere(1.02, 2), s);
    const auto rows = gui::numbers_model(out.report);
    auto find = [&](const std::string& label) {
        return std::find_if(rows.begin(), rows.end(),
                            [&](const gui::NumberRow& r) { return r.label == label; });
    };
    const auto fixture = find("normal deviation avg (degrees)");
    ASSERT_NE(fixture, rows.end());
    EXPECT_EQ(fixture->metric, "fixture_normal_deviation");
    EXPECT_EQ(fixture->value,
              engine::format_value(
                  out.report.metric("fixture_normal_deviation")->value("deviation.mean"), "%.6g"));
    const auto distance = find("distance max");
    ASSERT_NE(distance, rows.end());
    EXPECT_EQ(distance->value,
              engine::format_value(out.report.metric("distance")->value("field.max"), "%.6g"));
    EXPECT_EQ(distance->unit, "length");
    // Lengths also as a share of BASE's diagonal (the unit sphere's box: 2·sqrt(3)).
    const double max = *out.report.metric("distance")->value("field.max");
    EXPECT_EQ(distance->percent_of_diagonal,
              engine::format_value(100 * max / (2 * std::sqrt(3.0)), "%.3g") + "% of diag");
    EXPECT_EQ(fixture->percent_of_diagonal, "");  // degrees are no length
}

TEST(NumbersModel, AMetricThatDeclaresNothingShowsItsStatsAndScalars)
{
    engine::Report report;
    engine::MetricReport m;
    m.id = "metric.plain";
    m.key = "plain";
    Stats st;
    st.count = 2;
    st.mean = 1.5;
    st.max = 2;
    m.stats.emplace_back("field", st);
    m.scalars.emplace_back("things", 3);
    report.metrics.push_back(m);
    const auto rows = gui::numbers_model(report);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].label, "field mean");
    EXPECT_EQ(rows[0].value, "1.5");
    EXPECT_EQ(rows[1].value, "2");
    EXPECT_EQ(rows[2].label, "things");
    EXPECT_EQ(rows[2].value, "3");
}

// SPDX-License-Identifier: MIT
// The console summary of `compare` (engine/src/summary.cpp): units on every line, lengths also
// as a percentage of BASE's bounding-box diagonal, the two-direction table, warnings as lines.
#include "meshdiff/engine/summary.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
        out.push_back(l);
    }
    return out;
}

std::string line_starting(const std::string& text, const std::string& start)
{
    for (const auto& l : lines_of(text)) {
        if (l.rfind(start, 0) == 0) {
            return l;
        }
    }
    return "";
}

}  // namespace

TEST(Summary, EveryLineHasItsUnitAndLengthsAPercentageOfTheDiagonal)
{
    // Concentric spheres of radius 1 and 1.1: BASE's box is [-1, 1]^3, its diagonal 2·sqrt(3).
    const auto r = test::run_cli({"compare", "gen:sphere?slices=48&stacks=24",
                                  "gen:sphere?slices=48&stacks=24&radius=1.1", "--metrics",
                                  "distance,hausdorff,area_volume,topology"});
    ASSERT_EQ(r.status, 0) << r.err;
    const double diagonal = 2 * std::sqrt(3.0);
    EXPECT_NE(r.out.find("BASE's bounding-box diagonal: 3.4641 units"), std::string::npos)
        << r.out;
    const std::string h = line_starting(r.out, "hausdorff.symmetric.upper: ");
    ASSERT_FALSE(h.empty()) << r.out;
    double value = 0, pct = 0;
    ASSERT_EQ(std::sscanf(h.c_str(), "hausdorff.symmetric.upper: %lf (%lf%%)", &value, &pct), 2)
        << h;
    EXPECT_NEAR(value, 0.1, 0.01);  // the radii differ by 0.1; the tessellation adds a little
    EXPECT_NEAR(pct, 100 * value / diagonal, 0.005 * pct) << h;
    EXPECT_NE(h.find("[units]"), std::string::npos) << h;
    const std::string d = line_starting(r.out, "distance.field: mean ");
    EXPECT_NE(d.find("%)  rms "), std::string::npos) << d;
    EXPECT_NE(d.find("[units]"), std::string::npos) << d;
    EXPECT_NE(line_starting(r.out, "area_volume.area.change_pct: ").find("[%]"), std::string::npos);
    EXPECT_NE(line_starting(r.out, "topology.base.genus: 0  [count]"), "") << r.out;
    // Every line of the summary after the two mesh lines names a unit, or is a warning.
    for (const auto& l : lines_of(r.out)) {
        if (l.rfind("base:", 0) == 0 || l.rfind("other:", 0) == 0 ||
            l.rfind("BASE's bounding-box", 0) == 0 || l.rfind("warning: ", 0) == 0) {
            continue;
        }
        EXPECT_EQ(l.back(), ']') << l;
    }
}

TEST(Summary, BothDirectionsAreOneTableAndWarningsArePlainLines)
{
    const auto one = test::run_cli({"compare", "gen:icosphere?subdivisions=3", "gen:cube?n=4",
                                    "--metrics", "distance,gaussian_curvature"});
    const auto both = test::run_cli({"compare", "gen:icosphere?subdivisions=3", "gen:cube?n=4",
                                     "--metrics", "distance,gaussian_curvature",
                                     "--both-directions"});
    ASSERT_EQ(both.status, 0) << both.err;
    const auto lines = lines_of(both.out);
    // Two mesh lines, the diagonal, the header, 4 distance statistics, normals_opposite and 4
    // curvature statistics.
    ASSERT_GE(lines.size(), 13u) << both.out;
    EXPECT_NE(lines[3].find("BASE -> OTHER"), std::string::npos) << both.out;
    EXPECT_NE(lines[3].find("OTHER -> BASE"), std::string::npos) << both.out;
    const std::string mean = line_starting(both.out, "distance.field mean ");
    ASSERT_FALSE(mean.empty()) << both.out;
    // The forward cell is the one-direction run's number.
    const std::string forward = line_starting(one.out, "distance.field: mean ");
    const std::string first = forward.substr(std::string("distance.field: mean ").size());
    const std::string value = first.substr(0, first.find(" ("));
    EXPECT_NE(mean.find(value), std::string::npos) << mean << " / " << forward;
    EXPECT_NE(mean.find("units"), std::string::npos) << mean;
    EXPECT_EQ(both.out.find("reverse.distance"), std::string::npos) << both.out;
    for (const auto& l : lines_of(both.out)) {
        EXPECT_EQ(l.find("[\""), std::string::npos) << l;  // no inline JSON arrays
    }
}

TEST(Summary, SampledModesSayTheirSamplesAndSeed)
{
    const auto r = test::run_cli({"compare", "gen:sphere", "gen:icosphere", "--metrics",
                                  "distance", "--set", "distance.mode=montecarlo", "--set",
                                  "distance.samples=5000", "--seed", "7"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("distance.samples: 5000  [count]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("distance.seed: 7  [number]"), std::string::npos) << r.out;
    const auto exact = test::run_cli({"compare", "gen:sphere", "gen:icosphere", "--metrics",
                                      "distance"});
    EXPECT_EQ(exact.out.find("distance.samples"), std::string::npos) << exact.out;
}

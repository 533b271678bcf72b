// SPDX-License-Identifier: MIT
// End-to-end tests of the meshdiff command line (in process, through cli::run).
#include "cli.h"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

using namespace meshdiff;

namespace {

struct Run
{
    int status;
    std::string out, err;
};

Run run(std::vector<std::string> args)
{
    args.push_back("--plugin-dir");
    args.push_back(test::plugin_dir().string());
    std::ostringstream out, err;
    const int status = cli::run(args, out, err);
    return {status, out.str(), err.str()};
}

}  // namespace

TEST(Cli, InfoPrintsCounts)
{
    const auto r = run({"info", (test::test_data_dir() / "tetrahedron.off").string(), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["vertices"], 4);
    EXPECT_EQ(j["faces"], 4);
    EXPECT_NEAR(j["bbox_diagonal"].get<double>(), std::sqrt(3.0), 1e-15);
}

TEST(Cli, MissingFileIsOneErrorLineAndStatusOne)
{
    const auto r = run({"info", "/nonexistent/x.off"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/x.off"), std::string::npos);
}

TEST(Cli, BadUsageIsStatusTwo)
{
    EXPECT_EQ(run({}).status, 2);
    EXPECT_EQ(run({"frobnicate"}).status, 2);
    EXPECT_EQ(run({"info"}).status, 2);
    EXPECT_EQ(run({"info", "a.off", "--no-such-flag"}).status, 2);
    EXPECT_EQ(run({"info", "a.off", "--set", "novalue"}).status, 2);
}

TEST(Cli, UnknownSetKeyIsAnError)
{
    const auto r = run({"info", (test::test_data_dir() / "tetrahedron.off").string(), "--set",
                        "reader.off.nosuch=1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("nosuch"), std::string::npos);
}

TEST(Cli, PluginsJsonListsReadersWithExtensions)
{
    const auto r = run({"plugins", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    bool found = false;
    for (const auto& c : j["components"]) {
        if (c["id"] == "reader.off") {
            found = true;
            EXPECT_EQ(c["kind"], "reader");
            EXPECT_EQ(c["extensions"][0], ".off");
        }
    }
    EXPECT_TRUE(found);
    EXPECT_TRUE(j["load_errors"].empty());
}

TEST(Cli, HelpAndVersionSucceed)
{
    EXPECT_EQ(run({"--help"}).status, 0);
    const auto v = run({"--version"});
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.out.find("meshdiff 0."), std::string::npos);
}

TEST(Cli, SetOnAComponentOfAKindTheCommandDoesNotLoadIsStillChecked)
{
    // info loads readers and metrics only; --set on a simplifier loads simplifiers too, so a
    // good key passes and a bad one is still named, by full id and by short name.
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    EXPECT_EQ(run({"info", tet, "--set", "simplifier.quadric.schedule=heap"}).status, 0);
    EXPECT_EQ(run({"info", tet, "--set", "quadric.schedule=heap"}).status, 0);
    const auto bad = run({"info", tet, "--set", "simplifier.quadric.nosuch=1"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("nosuch"), std::string::npos);
    EXPECT_EQ(run({"info", tet, "--set", "simplifier.nosuch.key=1"}).status, 1);
}

TEST(Cli, EachCommandTakesOnlyItsOwnOptions)
{
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    // Options of another command are bad usage naming the command, not silently ignored.
    const auto faces = run({"compare", tet, tet, "--faces", "10"});
    EXPECT_EQ(faces.status, 2);
    EXPECT_NE(faces.err.find("compare does not take --faces"), std::string::npos) << faces.err;
    EXPECT_EQ(run({"simplify", tet, "o.off", "--images", "d"}).status, 2);
    EXPECT_EQ(run({"info", tet, "--csv", "x.csv"}).status, 2);
    EXPECT_EQ(run({"compare", tet, tet, "--method", "jade"}).status, 2);
    // The common options work everywhere.
    EXPECT_EQ(run({"info", tet, "--threads", "1", "--quiet"}).status, 0);
}

TEST(Cli, CommandHelpShowsThatCommandsOptionsAndExamples)
{
    const auto r = run({"compare", "--help"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("--both-directions"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("examples:"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("--method"), std::string::npos) << r.out;
    const auto s = run({"simplify", "--help"});
    EXPECT_NE(s.out.find("--max-error"), std::string::npos) << s.out;
    EXPECT_EQ(s.out.find("--both-directions"), std::string::npos) << s.out;
}

TEST(Cli, MetricsListTakesCommasAndRejectsAnEmptyList)
{
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    const auto ok = run({"compare", tet, tet, "--metrics", "distance,,area_volume"});
    ASSERT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("distance.field: mean 0 "), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("area_volume.area.change_pct: 0"), std::string::npos) << ok.out;
    EXPECT_EQ(run({"compare", tet, tet, "--metrics", ","}).status, 2);
}

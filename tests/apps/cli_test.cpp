// SPDX-License-Identifier: MIT
// End-to-end tests of the meshdiff command line (in process, through cli::run).

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshdiff/limits.h"
#include "meshdiff/mesh_io.h"
#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

TEST(Cli, InfoPrintsCounts)
{
    const auto r =
        test::run_cli({"info", (test::test_data_dir() / "tetrahedron.off").string(), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["vertices"], 4);
    EXPECT_EQ(j["faces"], 4);
    EXPECT_NEAR(j["bbox_diagonal"].get<double>(), std::sqrt(3.0), 1e-15);
}

TEST(Cli, MissingFileIsOneErrorLineAndStatusOne)
{
    const auto r = test::run_cli({"info", "/nonexistent/x.off"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/x.off"), std::string::npos);
}

TEST(Cli, BadUsageIsStatusTwo)
{
    EXPECT_EQ(test::run_cli({}).status, 2);
    EXPECT_EQ(test::run_cli({"frobnicate"}).status, 2);
    EXPECT_EQ(test::run_cli({"info"}).status, 2);
    EXPECT_EQ(test::run_cli({"info", "a.off", "--no-such-flag"}).status, 2);
    EXPECT_EQ(test::run_cli({"info", "a.off", "--set", "novalue"}).status, 2);
}

TEST(Cli, UnknownSetKeyIsAnError)
{
    const auto r = test::run_cli({"info", (test::test_data_dir() / "tetrahedron.off").string(),
                                  "--set", "reader.off.nosuch=1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("nosuch"), std::string::npos);
}

TEST(Cli, PluginsJsonListsReadersWithExtensions)
{
    const auto r = test::run_cli({"plugins", "--json"});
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
    EXPECT_EQ(test::run_cli({"--help"}).status, 0);
    const auto v = test::run_cli({"--version"});
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.out.find("meshdiff 0."), std::string::npos);
}

TEST(Cli, SetOnAComponentOfAKindTheCommandDoesNotLoadIsStillChecked)
{
    // info loads readers and metrics only; --set on a simplifier loads simplifiers too, so a
    // good key passes and a bad one is still named, by full id and by short name.
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    EXPECT_EQ(test::run_cli({"info", tet, "--set", "simplifier.quadric.schedule=heap"}).status, 0);
    EXPECT_EQ(test::run_cli({"info", tet, "--set", "quadric.schedule=heap"}).status, 0);
    const auto bad = test::run_cli({"info", tet, "--set", "simplifier.quadric.nosuch=1"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("nosuch"), std::string::npos);
    EXPECT_EQ(test::run_cli({"info", tet, "--set", "simplifier.nosuch.key=1"}).status, 1);
}

TEST(Cli, EachCommandTakesOnlyItsOwnOptions)
{
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    // Options of another command are bad usage naming the command, not silently ignored.
    const auto faces = test::run_cli({"compare", tet, tet, "--faces", "10"});
    EXPECT_EQ(faces.status, 2);
    EXPECT_NE(faces.err.find("compare does not take --faces"), std::string::npos) << faces.err;
    EXPECT_EQ(test::run_cli({"simplify", tet, "o.off", "--images", "d"}).status, 2);
    EXPECT_EQ(test::run_cli({"info", tet, "--csv", "x.csv"}).status, 2);
    EXPECT_EQ(test::run_cli({"compare", tet, tet, "--method", "jade"}).status, 2);
    // The common options work everywhere.
    EXPECT_EQ(test::run_cli({"info", tet, "--threads", "1", "--quiet"}).status, 0);
}

TEST(Cli, CommandHelpShowsThatCommandsOptionsAndExamples)
{
    const auto r = test::run_cli({"compare", "--help"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("--both-directions"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("examples:"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("--method"), std::string::npos) << r.out;
    const auto s = test::run_cli({"simplify", "--help"});
    EXPECT_NE(s.out.find("--max-error"), std::string::npos) << s.out;
    EXPECT_EQ(s.out.find("--both-directions"), std::string::npos) << s.out;
}

TEST(Cli, MetricsListTakesCommasAndRejectsAnEmptyList)
{
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    const auto ok = test::run_cli({"compare", tet, tet, "--metrics", "distance,,area_volume"});
    ASSERT_EQ(ok.status, 0) << ok.err;
    EXPECT_NE(ok.out.find("distance.field: mean 0 "), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("area_volume.area.change_pct: 0"), std::string::npos) << ok.out;
    EXPECT_EQ(test::run_cli({"compare", tet, tet, "--metrics", ","}).status, 2);
}

TEST(Cli, ThreadsAndSeedAreBounded)
{
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    // --threads 100000 crashed inside TBB's allocator; --seed -1 was stored as 2^64-1.
    const auto threads =
        test::run_cli({"compare", tet, tet, "--metrics", "distance", "--threads", "100000"});
    EXPECT_EQ(threads.status, 2);
    EXPECT_NE(threads.err.find("--threads 100000 is above the limit of"), std::string::npos)
        << threads.err;
    EXPECT_EQ(test::run_cli({"info", tet, "--threads", "-1"}).status, 2);
    const auto seed = test::run_cli({"compare", tet, tet, "--metrics", "distance", "--seed", "-1"});
    EXPECT_EQ(seed.status, 2);
    EXPECT_NE(seed.err.find("--seed expects a whole number"), std::string::npos) << seed.err;
    EXPECT_EQ(test::run_cli(
                  {"compare", tet, tet, "--metrics", "distance", "--seed", "18446744073709551616"})
                  .status,
              2);
    EXPECT_EQ(test::run_cli({"compare", tet, tet, "--metrics", "distance", "--seed",
                             "18446744073709551615", "--threads", "64"})
                  .status,
              0);
    EXPECT_EQ(test::run_cli({"info", tet, "--max-input-bytes", "-5"}).status, 2);
    const auto small = test::run_cli({"info", tet, "--max-input-bytes", "10"});
    EXPECT_EQ(small.status, 1);
    EXPECT_NE(small.err.find("(--max-input-bytes)"), std::string::npos) << small.err;
    EXPECT_EQ(test::run_cli({"info", tet, "--max-input-bytes", "1G"}).status, 0);
    EXPECT_EQ(test::run_cli({"info", tet, "--max-input-bytes", "10"}).status, 1);
    EXPECT_GE(max_input_bytes(), std::uint64_t{256} << 20);  // the default again after the run
}

TEST(Cli, AnOutputNeverReplacesAnInputOrAnotherOutput)
{
    const fs::path dir = test::temp_dir();
    const fs::path c = dir / "c.off";
    fs::copy_file(test::test_data_dir() / "tetrahedron.off", c);
    const std::string before = test::read_bytes(c);
    const std::string s = c.string();
    auto usage = [&](std::vector<std::string> args, const std::string& part) {
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    };
    usage({"simplify", s, s, "--method", "quadric", "--faces", "2"}, "is the input IN");
    usage({"compare", s, "gen:torus", "--csv", s}, "is the input BASE");
    const std::string x = (dir / "x").string();
    usage({"compare", s, s, "--report", x, "--csv", x}, "are the same file");
    usage({"compare", s, s, "--report", ""}, "--report: the file name is empty");
    usage({"compare", s, s, "--report", (dir / "no" / "r.json").string()}, "does not exist");
    usage({"compare", s, s, "--report", dir.string()}, "is a folder");
    usage({"compare", s, s, "--fields", (dir / "f.off").string()}, "cannot hold per-vertex");
    usage({"compare", s, s, "--fields", (dir / "f.obj").string()}, "cannot hold per-vertex");
    EXPECT_EQ(test::read_bytes(c), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Cli, DevicesAreWrittenInPlaceAndDashIsStandardOutput)
{
    const fs::path dir = test::temp_dir();
    const std::string tet = (test::test_data_dir() / "tetrahedron.off").string();
    const auto r = test::run_cli({"compare", tet, tet, "--metrics", "distance", "--report",
                                  "/dev/null", "--csv", "/dev/null"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(fs::status("/dev/null").type(), fs::file_type::character);
    // "-" writes the report to standard output, alone: run the executable to see its stdout.
    // note: appended piece by piece; GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
    std::string cmd;
    for (const std::string& part :
         {std::string("'"), test::cli_path().string(), std::string("' compare '"), tet,
          std::string("' '"), tet, std::string("' --metrics distance --report - > '"),
          (dir / "out").string(), std::string("'")}) {
        cmd += part;
    }
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const auto j = nlohmann::json::parse(test::read_bytes(dir / "out"));
    EXPECT_EQ(j["tool"]["name"], "meshdiff");
}

TEST(Cli, NewlinesInNamesDoNotForgeErrorLines)
{
    const auto r = test::run_cli({"info", "/nonexistent/a\nmeshdiff: error: forged.off"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("a\\nmeshdiff"), std::string::npos) << r.err;
}

TEST(Cli, CoordinatesBeyondTheRangeFailCleanlyInEveryCommand)
{
    // 1e39 crashed the BVH build (compare) and topology (info) with SIGSEGV.
    const std::string far =
        (test::test_data_dir() / "bad" / "off" / "coordinate_beyond_float.off").string();
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", far},
          std::vector<std::string>{"compare", far, "gen:torus"},
          std::vector<std::string>{"compare", "gen:torus", far, "--metrics", "hausdorff"}}) {
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.status, 1);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(far + ": vertex 2: coordinate 1e+39 is beyond the supported range"),
                  std::string::npos)
            << r.err;
    }
}

TEST(Cli, ReaderWarningsAreOneLineEachAndQuietSilencesThem)
{
    // A Blender 2.47 PLY: refused before ("not a PLY header line"), now read with one warning.
    const fs::path dir = test::temp_dir();
    const fs::path ply = dir / "blender.ply";
    write_file_atomic(ply,
                      "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, "
                      "source file: 'x.blend'\nelement vertex 3\nproperty float x\nproperty "
                      "float y\nproperty float z\nelement face 1\nproperty list uchar int "
                      "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const auto r = test::run_cli({"info", ply.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "meshdiff: warning: " + ply.string() +
                         ":3: ignored a header line that is not PLY: 'Created by Blender3D 247 - "
                         "www.blender.org, source file: 'x.blend''\n");
    const auto q = test::run_cli({"info", ply.string(), "--quiet"});
    EXPECT_EQ(q.status, 0);
    EXPECT_TRUE(q.err.empty()) << q.err;
}

TEST(Cli, EveryCommandChecksItsOutputsBeforeTheWork)
{
    const fs::path dir = test::temp_dir();
    const std::string file = (dir / "a_file").string();
    write_file_atomic(file, "x");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"render", "gen:torus", "-o", (dir / "no" / "x.png").string()},
          std::vector<std::string>{"study", file, "--out", file},
          std::vector<std::string>{"demo", "--out", file},
          std::vector<std::string>{"simplify", "gen:torus", (dir / "no" / "o.off").string(),
                                   "--method", "quadric", "--faces", "10"}}) {
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.status, 2) << args[0] << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

TEST(Cli, MoreThreadsThanCoresRunWithoutTbbWarnings)
{
    // Any count above the cores printed TBB's two-line "number of workers is limited" warning.
    const fs::path dir = test::temp_dir();
    std::string cmd;
    for (const std::string& part :
         {std::string("'"), test::cli_path().string(),
          std::string("' compare gen:torus gen:icosphere --metrics distance,hausdorff --quiet "
                      "--threads "),
          std::to_string(max_threads()), std::string(" 2>'"), (dir / "err").string(),
          std::string("' >/dev/null")}) {
        cmd += part;
    }
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(test::read_bytes(dir / "err"), "");
}

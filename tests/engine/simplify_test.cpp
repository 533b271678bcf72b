// SPDX-License-Identifier: MIT
// `meshdiff simplify`: target parsing and the command end to end through a real plugin.
#include "meshdiff/engine/simplify.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

constexpr const char* sphere = "gen:icosphere?subdivisions=4";  // 5120 faces

}  // namespace

TEST(SimplifyTarget, MaxErrorInMeshUnitsOrPercentOfDiagonal)
{
    const engine::TargetSpec a = engine::parse_max_error("0.01");
    EXPECT_EQ(a.kind, SimplifyTarget::Kind::MaxError);
    EXPECT_DOUBLE_EQ(a.value, 0.01);
    EXPECT_FALSE(a.percent_of_diagonal);
    const engine::TargetSpec b = engine::parse_max_error("0.5%diag");
    EXPECT_DOUBLE_EQ(b.value, 0.5);
    EXPECT_TRUE(b.percent_of_diagonal);
    for (const char* bad : {"", "abc", "1%dia", "%diag", "0.1 ", "1e"}) {
        EXPECT_THROW(engine::parse_max_error(bad), ParamError) << bad;
    }
}

TEST(SimplifyTarget, PercentOfDiagonalBecomesMeshUnits)
{
    const TriangleMesh cube = shapes::cube(2.0, 1);  // diagonal 2·sqrt(3)
    const SimplifyTarget t = engine::resolve_target(engine::parse_max_error("10%diag"), cube);
    EXPECT_NEAR(t.value, 0.1 * 2.0 * std::sqrt(3.0), 1e-15);
}

TEST(SimplifyTarget, OutOfRangeTargetsAreParamErrors)
{
    const TriangleMesh cube = shapes::cube(1.0, 1);
    using K = SimplifyTarget::Kind;
    EXPECT_THROW(engine::resolve_target({K::FaceCount, 0}, cube), ParamError);
    EXPECT_THROW(engine::resolve_target({K::Ratio, 0}, cube), ParamError);
    EXPECT_THROW(engine::resolve_target({K::Ratio, 1.5}, cube), ParamError);
    EXPECT_THROW(engine::resolve_target({K::MaxError, -1}, cube), ParamError);
    EXPECT_THROW(engine::resolve_target({K::MaxError, std::nan("")}, cube), ParamError);
    EXPECT_EQ(SimplifyTarget({K::Ratio, 0.25}).faces_for(5120), 1280u);
    EXPECT_EQ(SimplifyTarget({K::FaceCount, 0.2}).faces_for(5120), 1u);
}

TEST(SimplifyCommand, WritesTheMeshAndAReportThatAgree)
{
    const auto dir = test::temp_dir();
    const auto out_path = dir / "out.ply";
    const auto report_path = dir / "r.json";
    const test::CliRun r =
        test::run_cli({"simplify", sphere, out_path.string(), "--method", "quadric", "--faces",
                       "1000", "--report", report_path.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find("simplifier.quadric: 5120 -> "), std::string::npos) << r.out;

    Registry reg;
    reg.load_directory(test::plugin_dir());
    const TriangleMesh written = load_mesh(reg, out_path.string());
    const auto j = nlohmann::json::parse(test::read_bytes(report_path));
    EXPECT_EQ(j["method"], "simplifier.quadric");
    EXPECT_EQ(j["input"]["faces"], 5120);
    EXPECT_EQ(j["target"]["faces"], 1000);
    EXPECT_EQ(j["output"]["faces"], written.n_faces());
    EXPECT_EQ(j["output"]["vertices"], written.n_vertices());
    EXPECT_LE(std::abs(static_cast<double>(written.n_faces()) - 1000.0), 5.0);
    EXPECT_GE(j["reported_error"].get<double>(), 0.0);
    EXPECT_TRUE(j["params"].is_object());
}

TEST(SimplifyCommand, SameInputSameBytes)
{
    const auto dir = test::temp_dir();
    for (const char* name : {"a.ply", "b.ply"}) {
        ASSERT_EQ(test::run_cli({"simplify", sphere, (dir / name).string(), "--method",
                                 "simplifier.quadric", "--ratio", "0.3"})
                      .status,
                  0);
    }
    EXPECT_EQ(test::read_bytes(dir / "a.ply"), test::read_bytes(dir / "b.ply"));
}

TEST(SimplifyCommand, BadUsageIsStatusTwo)
{
    const std::string out = (test::temp_dir() / "o.ply").string();
    EXPECT_EQ(test::run_cli({"simplify", sphere, out, "--faces", "10"}).status, 2);  // no method
    EXPECT_EQ(test::run_cli({"simplify", sphere, out, "--method", "quadric"}).status,
              2);  // no target
    EXPECT_EQ(test::run_cli({"simplify", sphere, out, "--method", "quadric", "--faces", "10",
                             "--ratio", "0.5"})
                  .status,
              2);
    EXPECT_EQ(
        test::run_cli({"simplify", sphere, out, "--method", "quadric", "--max-error", "x%"}).status,
        2);
    EXPECT_EQ(test::run_cli({"simplify", sphere, "--method", "quadric", "--faces", "10"}).status,
              2);
}

TEST(SimplifyCommand, FailuresAreOneLineAndWriteNothing)
{
    const auto dir = test::temp_dir();
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"simplify", sphere, (dir / "a.ply").string(), "--method", "nosuch", "--faces", "10"},
             {"simplify", sphere, (dir / "a.xyz").string(), "--method", "quadric", "--faces", "10"},
             {"simplify", sphere, (dir / "a.ply").string(), "--method", "quadric", "--ratio", "2"},
             {"simplify", "/nonexistent.off", (dir / "a.ply").string(), "--method", "quadric",
              "--faces", "10"}}) {
        const test::CliRun r = test::run_cli(args);
        EXPECT_EQ(r.status, 1) << args[4];
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

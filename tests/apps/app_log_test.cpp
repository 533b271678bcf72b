// SPDX-License-Identifier: MIT
// The apps' log (apps/log) through the CLI: -v, --log-level, MESHDIFF_LOG, --log-file and
// --quiet; warnings keep their one-line form; core's handlers come back after each command.
#include "app_log.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/log.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/warnings.h"
#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

std::size_t count_of(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

//! MESHDIFF_LOG set for one scope.
struct EnvScope
{
    explicit EnvScope(const char* value) { ::setenv("MESHDIFF_LOG", value, 1); }
    ~EnvScope() { ::unsetenv("MESHDIFF_LOG"); }
};

}  // namespace

TEST(AppLog, TheDefaultPrintsNoLogLines)
{
    const auto r = test::run_cli({"info", "gen:sphere"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(log_enabled(LogLevel::Warn));  // the command's handler is gone again
}

TEST(AppLog, VerboseLogsPluginLoadingAndTimings)
{
    auto r = test::run_cli({"info", "gen:sphere", "-v"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("meshdiff: debug: plugin "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": registered reader.gen"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("meshdiff: info: meshdiff info took "), std::string::npos) << r.err;
    r = test::run_cli(
        {"compare", "gen:sphere", "gen:icosphere", "--metrics", "distance", "--log-level", "info"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("debug:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("meshdiff: info: compare: load "), std::string::npos) << r.err;
    r = test::run_cli({"info", "gen:sphere", "--log-level", "loud"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("log level 'loud': expected trace, debug, info, warn, error or off"),
              std::string::npos)
        << r.err;
}

TEST(AppLog, TheVariableSetsTheLevelAndTheOptionWins)
{
    {
        EnvScope env("debug");
        auto r = test::run_cli({"info", "gen:sphere"});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.err.find("meshdiff: debug: plugin "), std::string::npos) << r.err;
        r = test::run_cli({"info", "gen:sphere", "--log-level", "warn"});
        EXPECT_EQ(r.err, "");
    }
    EnvScope env("chatty");
    const auto r = test::run_cli({"info", "gen:sphere"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("MESHDIFF_LOG: log level 'chatty'"), std::string::npos) << r.err;
}

TEST(AppLog, TheLogFileIsAppendedTimestampedAndGetsTheError)
{
    const fs::path dir = test::temp_dir();
    const std::string log = (dir / "run.log").string();
    auto r = test::run_cli({"info", "gen:sphere", "--log-file", log, "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    r = test::run_cli({"info", (dir / "missing.off").string(), "--log-file", log});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(count_of(r.err, "\n"), 1u) << r.err;  // the one error line, as always
    const std::string text = test::read_bytes(log);
    EXPECT_EQ(count_of(text, "[info] meshdiff info took "), 1u) << text;
    EXPECT_EQ(count_of(text, "[info] meshdiff info 0."), 2u) << text;
    EXPECT_NE(text.find("[error] " + (dir / "missing.off").string() + ": cannot open"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.substr(0, 2), "20");  // a timestamp

    // Never an input, and its folder must exist.
    const std::string mesh = (dir / "c.off").string();
    write_file_atomic(mesh, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    r = test::run_cli({"info", mesh, "--log-file", mesh});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--log-file"), std::string::npos) << r.err;
    r = test::run_cli({"info", "gen:sphere", "--log-file", (dir / "no" / "x.log").string()});
    EXPECT_EQ(r.status, 2);
}

TEST(AppLog, WarningsKeepTheirLineAndTheRingKeepsTheLast)
{
    std::ostringstream err;
    {
        app::AppLogOptions o;
        o.level = "info";
        o.keep_lines = 2;
        app::AppLog log(o, err);
        EXPECT_EQ(log.level(), LogLevel::Info);
        warn("x.ply: header line 3 is not PLY; ignored");
        log_message(LogLevel::Debug, "not shown at info");
        log_message(LogLevel::Info, "one");
        log_message(LogLevel::Info, "two\nforged");
        EXPECT_EQ(log.recent(), (std::vector<std::string>{"info: one", "info: two\\nforged"}));
    }
    EXPECT_EQ(err.str(),
              "meshdiff: warning: x.ply: header line 3 is not PLY; ignored\n"
              "meshdiff: info: one\nmeshdiff: info: two\\nforged\n");
    EXPECT_FALSE(log_enabled(LogLevel::Error));
    EXPECT_EQ(parse_log_level("WARNING"), LogLevel::Warn);
    EXPECT_THROW(parse_log_level(""), ParamError);
}

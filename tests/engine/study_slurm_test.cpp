// SPDX-License-Identifier: MIT
// The Slurm executor of `meshdiff study`: the plan and scripts everywhere, and a real one-node
// cluster (tests/slurm/cluster.sh) where the tests run as root with Slurm installed.
#include "meshdiff/engine/study_slurm.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshdiff/engine/compare.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "cli_run.h"
#include "test_support.h"

namespace meshdiff {
namespace {

namespace fs = std::filesystem;

//! The trial study of the issue: the built-in isosurface (coarse), three methods, two levels,
//! every metric.
const char* trial_spec = R"({
  "name": "slurm trial",
  "seed": 1,
  "datasets": [{"name": "iso", "mesh": "gen:isosurface?resolution=30"}],
  "methods": ["quadric", "meshoptimizer", "openmesh"],
  "levels": [{"ratio": 0.5}, {"ratio": 0.2}],
  "images": {"size": [160, 120]}
})";

fs::path write_spec(const fs::path& dir, const std::string& text)
{
    const fs::path p = dir / "spec.json";
    std::ofstream(p) << text;
    return p;
}

struct Shell
{
    int status;
    std::string out;
};

//! Runs a shell command line, standard error with standard output.
Shell sh(const std::string& cmd)
{
    Shell r{-1, {}};
    FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!pipe) {
        return r;
    }
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) {
        r.out += buf;
    }
    const int st = ::pclose(pipe);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

std::string quoted(const fs::path& p)
{
    return "'" + p.string() + "'";
}

TEST(StudySlurm, ShellWordsKeepQuotedSpaces)
{
    EXPECT_EQ(engine::split_shell_words("  --partition=long  --comment='two words' -J\"x y\""),
              (std::vector<std::string>{"--partition=long", "--comment=two words", "-Jx y"}));
    EXPECT_TRUE(engine::split_shell_words("").empty());
    EXPECT_THROW(engine::split_shell_words("--comment='open"), Error);
}

TEST(StudySlurm, TaskMemoryGrowsWithTheDatasetAndCoversBothStages)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const fs::path dir = test::temp_dir();
    const engine::StudySpec spec =
        engine::parse_study_spec(trial_spec, write_spec(dir, trial_spec), reg);
    const auto tasks = engine::plan_study(spec);
    ASSERT_EQ(tasks.size(), 6u);
    EXPECT_EQ(tasks[4].label(), "iso / meshoptimizer / ratio 0.2");
    const MeshCounts small{5e4, 1e5, true}, large{5e6, 1e7, true};
    const auto a = engine::estimate_study_task(reg, spec, tasks[0], small);
    const auto b = engine::estimate_study_task(reg, spec, tasks[0], large);
    EXPECT_NEAR((b.bytes - engine::process_bytes) / (a.bytes - engine::process_bytes), 100, 1)
        << "linear in the dataset's faces";
    // At least the simplification alone and the comparison alone.
    const auto simplify = engine::estimate_simplify(reg, large, "quadric");
    EXPECT_GE(b.bytes, simplify.bytes);
    EXPECT_GE(b.bytes, engine::estimate_compare(reg, large, {2.5e6, 5e6, true},
                                                engine::default_metrics(reg, {}), false, true)
                           .bytes);
    EXPECT_EQ(b.what, "task 0 (iso / quadric / ratio 0.5, 10M triangles)");
    // The limit: a quarter and 64 MB above, in whole MiB.
    const std::uint64_t limit = engine::task_memory_limit(b);
    EXPECT_EQ(limit % (1 << 20), 0u);
    EXPECT_GE(double(limit), 1.25 * b.bytes + 64e6);
    EXPECT_LT(double(limit), 1.25 * b.bytes + 64e6 + (1 << 20));
}

TEST(StudySlurmCli, DryRunPrintsBothScriptsAndSubmitsNothing)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    const auto r = test::run_cli({"study", spec.string(), "--out", (dir / "out").string(),
                                  "--executor", "slurm", "--dry-run", "--max-parallel", "2",
                                  "--slurm-args", "--partition=long --time=1:00:00"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("#SBATCH --array=0,1,2,3,4,5%2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("# sbatch --parsable --partition=long --time=1:00:00 array.sh"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("--dependency=afterany:ARRAY_JOB gather.sh"), std::string::npos);
    EXPECT_NE(r.out.find("--task \"$SLURM_ARRAY_TASK_ID\""), std::string::npos);
    EXPECT_NE(r.out.find(" --gather\n"), std::string::npos);
    EXPECT_TRUE(std::regex_search(r.out, std::regex("#SBATCH --mem=[0-9]+M\n")));
    EXPECT_FALSE(fs::exists(dir / "out" / "slurm")) << "a dry run writes nothing";
}

TEST(StudySlurmCli, NoSbatchIsOneLineAndNothingIsPlanned)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    const char* old = std::getenv("PATH");
    const std::string saved = old ? old : "";
    ::setenv("PATH", dir.c_str(), 1);  // a folder without sbatch
    const auto r = test::run_cli(
        {"study", spec.string(), "--out", (dir / "out").string(), "--executor", "slurm"});
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.substr(r.err.find("meshdiff: error:")),
              "meshdiff: error: study --executor slurm: sbatch not found on PATH (install "
              "Slurm's client or submit from a login node)\n");
    EXPECT_NE(r.err.find("meshdiff: warning: " + (dir / "out").string() + " is under /tmp"),
              std::string::npos)
        << "test::temp_dir is in /tmp";
    EXPECT_FALSE(fs::exists(dir / "out" / "slurm" / "manifest.json"));
}

TEST(StudySlurmCli, StatusWithoutAPlanAndBadOptionsAreClear)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    auto r = test::run_cli({"study", spec.string(), "--out", dir.string(), "--status"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no Slurm plan here"), std::string::npos) << r.err;
    r = test::run_cli({"study", spec.string(), "--out", dir.string(), "--executor", "pbs"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--executor pbs: expected local or slurm"), std::string::npos);
    r = test::run_cli({"study", spec.string(), "--out", dir.string(), "--dry-run"});
    EXPECT_EQ(r.status, 2);
    r = test::run_cli({"study", spec.string(), "--out", dir.string(), "--task", "99"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("study --task 99: the plan has tasks 0 to 5"), std::string::npos) << r.err;
}

TEST(StudySlurmCli, ATaskRunAloneWritesItsCacheAndMarker)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    const auto r = test::run_cli(
        {"study", spec.string(), "--out", (dir / "out").string(), "--task", "4", "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("task 4 (iso / meshoptimizer / ratio 0.2)"), std::string::npos);
    const auto marker =
        nlohmann::json::parse(test::read_bytes(dir / "out" / "slurm" / "tasks" / "4.json"));
    EXPECT_EQ(marker["state"], "done");
    ASSERT_EQ(marker["files"].size(), 4u);
    for (const auto& f : marker["files"]) {
        EXPECT_TRUE(fs::exists(f.get<std::string>())) << f;
    }
    // Then the gather of a study whose other tasks never ran names the first missing one.
    const auto g =
        test::run_cli({"study", spec.string(), "--out", (dir / "out").string(), "--gather", "-q"});
    EXPECT_EQ(g.status, 1);
    EXPECT_NE(g.err.find("study: task 0 (iso / quadric / ratio 0.5) has no simplified mesh"),
              std::string::npos)
        << g.err;
}

//! A fake Slurm on PATH: sbatch answers job ids from a list (or fails where the list says
//! "fail"), scancel records its arguments.
fs::path fake_slurm(const fs::path& dir, const std::string& answers)
{
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    std::ofstream(dir / "answers") << answers;
    std::ofstream(bin / "sbatch") << "#!/bin/sh\n"
                                     "a=$(head -n1 '"
                                  << (dir / "answers").string()
                                  << "')\n"
                                     "sed -i 1d '"
                                  << (dir / "answers").string()
                                  << "'\n"
                                     "if [ \"$a\" = fail ]; then\n"
                                     "  echo 'sbatch: error: Batch job submission failed: Invalid "
                                     "account or account/partition combination specified' >&2\n"
                                     "  exit 1\n"
                                     "fi\n"
                                     "echo \"$a\"\n";
    std::ofstream(bin / "scancel")
        << "#!/bin/sh\necho \"$@\" >> '" << (dir / "cancelled").string() << "'\n";
    fs::permissions(bin / "sbatch", fs::perms::owner_all);
    fs::permissions(bin / "scancel", fs::perms::owner_all);
    return bin;
}

//! The trial study submitted to DIR/out with the fake Slurm first on PATH.
test::CliRun submit_with_fake_slurm(const fs::path& dir, const std::string& answers)
{
    const fs::path spec = write_spec(dir, trial_spec);
    const fs::path bin = fake_slurm(dir, answers);
    const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
    auto r = test::run_cli(
        {"study", spec.string(), "--out", (dir / "out").string(), "--executor", "slurm", "-q"});
    ::setenv("PATH", saved.c_str(), 1);
    return r;
}

TEST(StudySlurmCli, ARefusedGatherJobCancelsTheArraySoNothingIsHalfSubmitted)
{
    const fs::path dir = test::temp_dir();
    const auto r = submit_with_fake_slurm(dir, "77\nfail\n");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("meshdiff: error: study --executor slurm: sbatch refused gather.sh: "
                         "sbatch: error: Batch job submission failed: Invalid account"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(test::read_bytes(dir / "cancelled"), "77\n");
    const auto manifest =
        nlohmann::json::parse(test::read_bytes(dir / "out" / "slurm" / "manifest.json"));
    EXPECT_TRUE(manifest["submissions"].empty()) << "no submission recorded";
    EXPECT_EQ(manifest["tasks"].size(), 6u);
}

TEST(StudySlurmCli, ARefusedArrayIsOneLineAndCancelsNothing)
{
    const fs::path dir = test::temp_dir();
    const auto r = submit_with_fake_slurm(dir, "fail\n");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("sbatch refused array.sh: sbatch: error: Batch job submission failed"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "cancelled"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(StudySharedCache, TwoStudiesWritingOneCacheAtOnceNeverCorruptIt)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    const std::string run = quoted(test::cli_path()) + " study " + quoted(spec) + " --out " +
                            quoted(dir / "out") + " -q --plugin-dir " + quoted(test::plugin_dir());
    // Two processes on the same DIR at once: each computes every task and writes the same
    // cache names; whichever rename comes last, every file is whole.
    const Shell both = sh("(" + run + " > " + quoted(dir / "a.log") + " 2>&1 & " + run + " > " +
                          quoted(dir / "b.log") + " 2>&1 & wait %1 && wait %2)");
    ASSERT_EQ(both.status, 0) << test::read_bytes(dir / "a.log") << test::read_bytes(dir / "b.log");
    Registry reg;
    reg.load_directory(test::plugin_dir());
    std::size_t meshes = 0;
    for (const auto& e : fs::directory_iterator(dir / "out" / "cache")) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(name.find(".tmp"), std::string::npos) << "a temporary file left: " << name;
        if (e.path().extension() == ".ply") {
            EXPECT_NO_THROW(load_mesh(reg, e.path().string())) << name;
            ++meshes;
        } else {
            EXPECT_NO_THROW((void)nlohmann::json::parse(test::read_bytes(e.path()))) << name;
        }
    }
    EXPECT_EQ(meshes, 12u) << "6 simplified meshes and 6 field meshes";
    // And a third run finds every task in the cache.
    const Shell again =
        sh(run.substr(0, run.find(" -q")) + " --plugin-dir " + quoted(test::plugin_dir()));
    EXPECT_NE(again.out.find("6 combinations (6 from the cache)"), std::string::npos) << again.out;
}

// ---- a real cluster ------------------------------------------------------------------------

//! A one-node cluster for the test's lifetime, stopped by pid at the end.
class SlurmCluster : public ::testing::Test
{
protected:
    void SetUp() override
    {
        if (::geteuid() != 0) {
            GTEST_SKIP() << "the one-node Slurm cluster needs root (CI runs as root)";
        }
        if (!fs::exists("/usr/sbin/slurmctld") || !fs::exists("/usr/sbin/slurmd") ||
            !fs::exists("/usr/sbin/munged")) {
            GTEST_SKIP() << "Slurm is not installed (scripts/setup installs slurmctld, slurmd, "
                            "slurm-client and munge)";
        }
        // slurmd's socket paths must stay under 108 bytes: a short folder of its own.
        char name[] = "/tmp/mdslurm.XXXXXX";
        ASSERT_NE(::mkdtemp(name), nullptr);
        state_ = name;
        const Shell up = sh(quoted(script()) + " start " + quoted(state_));
        if (up.status != 0) {
            // The machine cannot run the daemons (no munge key, ports taken, a container
            // without the rights): the environment, not the executor, so a skip that says why.
            (void)sh(quoted(script()) + " stop " + quoted(state_));
            GTEST_SKIP() << "the one-node Slurm cluster did not start: " << up.out;
        }
        std::string conf = up.out.substr(0, up.out.find('\n'));
        ::setenv("SLURM_CONF", conf.c_str(), 1);
        started_ = true;
    }
    void TearDown() override
    {
        if (started_) {
            (void)sh("scancel --full --quiet -u root");
            (void)sh(quoted(script()) + " stop " + quoted(state_));
            ::unsetenv("SLURM_CONF");
            std::error_code ec;
            fs::remove_all(state_, ec);
        }
    }
    static fs::path script()
    {
        return fs::path(MESHDIFF_TEST_SOURCE_DIR) / "tests/slurm/cluster.sh";
    }

    //! `meshdiff ARGS` as a process (the nodes run this same binary).
    static Shell cli(const std::string& args)
    {
        return sh(quoted(test::cli_path()) + " " + args + " --plugin-dir " +
                  quoted(test::plugin_dir()));
    }
    //! Waits until squeue no longer lists `job` (at most 120 s).
    [[nodiscard]] static bool wait_for(const std::string& job)
    {
        for (int i = 0; i < 240; ++i) {
            const Shell q = sh("squeue -h -j " + job + " -o %i");
            if (q.status != 0 || q.out.find_first_not_of(" \n") == std::string::npos) {
                return true;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
        ADD_FAILURE() << "job " << job << " still queued after 120 s";
        return false;
    }
    //! The job ids and task list of a submission's summary line.
    struct Submitted
    {
        std::string array, gather;
        std::vector<int> tasks;
    };
    static Submitted parse(const std::string& out)
    {
        Submitted s;
        std::smatch m;
        if (std::regex_search(out, m, std::regex("job array ([0-9]+) \\(tasks([0-9 ]+);"))) {
            s.array = m[1];
            std::istringstream ids(m[2].str());
            for (int id; ids >> id;) s.tasks.push_back(id);
        }
        if (std::regex_search(out, m, std::regex("gather job ([0-9]+)"))) {
            s.gather = m[1];
        }
        return s;
    }

    fs::path state_;
    bool started_ = false;
};

//! results.csv without the simplifier's time column (the only timing in it).
std::string without_timings(const std::string& csv)
{
    std::istringstream lines(csv);
    std::string out, line;
    int time_column = -1;
    while (std::getline(lines, line)) {
        // Cells split at commas outside "..." (the target cell holds JSON).
        std::vector<std::string> cells(1);
        bool quoted_cell = false;
        for (const char c : line) {
            if (c == '"') {
                quoted_cell = !quoted_cell;
            }
            if (c == ',' && !quoted_cell) {
                cells.emplace_back();
            } else {
                cells.back() += c;
            }
        }
        if (time_column < 0) {
            time_column =
                static_cast<int>(std::find(cells.begin(), cells.end(), "time_s") - cells.begin());
        }
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (static_cast<int>(i) != time_column)
                out += cells[i] + ",";
        }
        out += "\n";
    }
    return out;
}

//! tables.md without its time column ("time (s)" in the quality tables).
std::string tables_without_timings(const std::string& md)
{
    std::istringstream lines(md);
    std::string out, line;
    int time_cell = -1;
    while (std::getline(lines, line)) {
        if (line.rfind("|", 0) != 0) {
            out += line + "\n";
            time_cell = -1;
            continue;
        }
        std::vector<std::string> cells;
        std::stringstream cs(line);
        for (std::string c; std::getline(cs, c, '|');) cells.push_back(c);
        if (time_cell < 0) {
            for (std::size_t i = 0; i < cells.size(); ++i) {
                if (cells[i].find("time") != std::string::npos)
                    time_cell = static_cast<int>(i);
            }
        }
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (static_cast<int>(i) != time_cell)
                out += cells[i] + "|";
        }
        out += "\n";
    }
    return out;
}

//! The fixture's helpers for the scenario functions below.
struct SlurmClusterAccess : SlurmCluster
{
    using SlurmCluster::cli;
    using SlurmCluster::parse;
    using SlurmCluster::Submitted;
    using SlurmCluster::wait_for;
    void TestBody() override {}
};

//! 1-3 of the issue: the array, the gather, reruns of what is missing.
void run_reruns(SlurmClusterAccess& c)
{
    const fs::path dir = test::temp_dir();
    const fs::path spec = write_spec(dir, trial_spec);
    const fs::path out = dir / "out";
    const std::string study = "study " + quoted(spec) + " --out " + quoted(out);

    // 1. Every task, then the gather job: the local run's numbers.
    Shell r = c.cli(study + " --executor slurm");
    ASSERT_EQ(r.status, 0) << r.out;
    SlurmClusterAccess::Submitted s = c.parse(r.out);
    EXPECT_EQ(s.tasks, (std::vector<int>{0, 1, 2, 3, 4, 5})) << r.out;
    ASSERT_FALSE(s.gather.empty()) << r.out;
    ASSERT_TRUE(c.wait_for(s.gather));
    const Shell local = c.cli("study " + quoted(spec) + " --out " + quoted(dir / "local") + " -q");
    ASSERT_EQ(local.status, 0) << local.out;
    ASSERT_TRUE(fs::exists(out / "results.csv")) << test::read_bytes(out / "slurm/logs/gather.log");
    EXPECT_EQ(without_timings(test::read_bytes(out / "results.csv")),
              without_timings(test::read_bytes(dir / "local" / "results.csv")));
    EXPECT_EQ(tables_without_timings(test::read_bytes(out / "tables.md")),
              tables_without_timings(test::read_bytes(dir / "local" / "tables.md")));
    EXPECT_TRUE(fs::exists(out / "index.html"));
    r = c.cli(study + " --status");
    EXPECT_NE(r.out.find("6 tasks: 6 done, 0 running, 0 pending, 0 failed, 0 missing"),
              std::string::npos)
        << r.out;

    // 2. Two tasks' cached results deleted: exactly those two run again.
    for (const int id : {1, 4}) {
        const auto marker = nlohmann::json::parse(
            test::read_bytes(out / "slurm" / "tasks" / (std::to_string(id) + ".json")));
        fs::remove(marker["files"][1].get<std::string>());  // the report
    }
    r = c.cli(study + " --executor slurm");
    ASSERT_EQ(r.status, 0) << r.out;
    s = c.parse(r.out);
    EXPECT_EQ(s.tasks, (std::vector<int>{1, 4})) << r.out;
    ASSERT_TRUE(c.wait_for(s.gather));

    // 3. One task submitted held and cancelled before it ran: the next run submits just it.
    {
        const auto marker =
            nlohmann::json::parse(test::read_bytes(out / "slurm" / "tasks" / "2.json"));
        fs::remove(marker["files"][0].get<std::string>());  // the fields
    }
    r = c.cli(study + " --executor slurm --slurm-args --hold");
    ASSERT_EQ(r.status, 0) << r.out;
    s = c.parse(r.out);
    EXPECT_EQ(s.tasks, (std::vector<int>{2})) << r.out;
    r = c.cli(study + " --status");
    EXPECT_NE(r.out.find("1 pending"), std::string::npos) << r.out;
    (void)sh("scancel " + s.array + " " + s.gather);
    ASSERT_TRUE(c.wait_for(s.array));
    ASSERT_TRUE(c.wait_for(s.gather));
    r = c.cli(study + " --executor slurm");
    ASSERT_EQ(r.status, 0) << r.out;
    s = c.parse(r.out);
    EXPECT_EQ(s.tasks, (std::vector<int>{2})) << r.out;
    ASSERT_TRUE(c.wait_for(s.gather));
    r = c.cli(study + " --status");
    EXPECT_NE(r.out.find("6 tasks: 6 done"), std::string::npos) << r.out;
}

//! 4: a task that fails is reported with its error line.
void run_failure(SlurmClusterAccess& c)
{
    const fs::path dir = test::temp_dir();
    // A precomputed mesh cut short: its task fails with the reader's error line.
    std::ofstream(dir / "cut.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 1\n"
                                      "property list uchar int vertex_indices\nend_header\n0 0 0\n";
    const std::string text = R"({
      "name": "one bad task", "seed": 1,
      "datasets": [{"name": "iso", "mesh": "gen:isosurface?resolution=20"}],
      "methods": ["quadric"], "levels": [{"ratio": 0.5}],
      "precomputed": [{"dataset": "iso", "method": "cut", "level": "x", "mesh": ")" +
                             (dir / "cut.ply").string() + R"("}],
      "images": {"enabled": false}
    })";
    const fs::path spec = write_spec(dir, text);
    const std::string study = "study " + quoted(spec) + " --out " + quoted(dir / "out");
    Shell r = c.cli(study + " --executor slurm");
    ASSERT_EQ(r.status, 0) << r.out;
    const SlurmClusterAccess::Submitted s = c.parse(r.out);
    EXPECT_EQ(s.tasks, (std::vector<int>{0, 1})) << r.out;
    ASSERT_TRUE(c.wait_for(s.gather));
    r = c.cli(study + " --status");
    EXPECT_NE(r.out.find("  0  done  iso / quadric / ratio 0.5"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  1  failed  iso / cut / x"), std::string::npos) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("      error: .*cut\\.ply.*\n"))) << r.out;
    EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
    // The gather job wrote nothing and said why.
    EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
    EXPECT_NE(test::read_bytes(dir / "out" / "slurm" / "logs" / "gather.log")
                  .find("study: task 1 (iso / cut / x): "),
              std::string::npos);
}

// One test, one cluster: the scenarios share it and run one after another (two clusters on one
// machine would share munged and the ports).
TEST_F(SlurmCluster, StudiesRunAsArraysRerunWhatIsMissingAndReportFailures)
{
    SlurmClusterAccess c;
    run_reruns(c);
    run_failure(c);
}

}  // namespace
}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// Outputs: real errno texts, links written through, devices in place, FIFOs refused, a run's
// outputs committed together, temporaries removed on a signal, and the checks before the work.
#include "meshdiff/output_files.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

std::size_t entries(const fs::path& dir)
{
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string message_of(const std::function<void()>& f)
{
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(WriteFileAtomic, ReportsTheRealErrnoText)
{
    const fs::path dir = test::temp_dir();
    fs::create_directory(dir / "sub");
    // A folder as the output said "cannot replace: Success" (the error code was reused).
    const std::string what = message_of([&] { write_file_atomic(dir / "sub", "x"); });
    EXPECT_NE(what.find("sub: is a folder, not a regular file; not replaced"), std::string::npos)
        << what;
    EXPECT_EQ(what.find("Success"), std::string::npos) << what;
    const std::string missing = message_of([&] { write_file_atomic(dir / "no" / "x.txt", "x"); });
    EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << missing;
    EXPECT_EQ(entries(dir), 1u);  // no temporary left behind
}

TEST(WriteFileAtomic, WritesThroughASymlinkToItsTarget)
{
    const fs::path dir = test::temp_dir();
    write_file_atomic(dir / "target.txt", "old");
    fs::create_symlink("target.txt", dir / "link.txt");
    write_file_atomic(dir / "link.txt", "new");
    EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
    EXPECT_EQ(test::read_bytes(dir / "target.txt"), "new");
    // A dangling link is written through too, as a shell's `>` does.
    fs::create_symlink("later.txt", dir / "dangling.txt");
    write_file_atomic(dir / "dangling.txt", "made");
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.txt"));
    EXPECT_EQ(test::read_bytes(dir / "later.txt"), "made");
}

TEST(WriteFileAtomic, DevicesAreWrittenInPlaceAndFifosRefused)
{
    write_file_atomic("/dev/null", "discarded");
    struct stat st
    {
    };
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));  // the rename scheme made it a regular file
    if (fs::exists("/dev/full")) {
        const std::string what = message_of([] { write_file_atomic("/dev/full", "x"); });
        EXPECT_NE(what.find("No space left on device"), std::string::npos) << what;
        ASSERT_EQ(::stat("/dev/full", &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode));
    }
    const fs::path dir = test::temp_dir();
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    const std::string what = message_of([&] { write_file_atomic(dir / "fifo", "x"); });
    EXPECT_NE(what.find("FIFO"), std::string::npos) << what;
    EXPECT_EQ(fs::status(dir / "fifo").type(), fs::file_type::fifo);
}

TEST(OutputBatch, OutputsAppearTogetherAtCommitOrNotAtAll)
{
    const fs::path dir = test::temp_dir();
    write_file_atomic(dir / "r.csv", "old csv");
    {
        OutputBatch batch;
        write_file_atomic(dir / "r.json", "json");
        write_file_atomic(dir / "r.csv", "new csv");
        EXPECT_FALSE(fs::exists(dir / "r.json"));
        EXPECT_EQ(test::read_bytes(dir / "r.csv"), "old csv");
        batch.commit();
    }
    EXPECT_EQ(test::read_bytes(dir / "r.json"), "json");
    EXPECT_EQ(test::read_bytes(dir / "r.csv"), "new csv");
    {
        OutputBatch failed;  // the run fails before commit: nothing changes, nothing is left
        write_file_atomic(dir / "r.json", "half");
        write_file_atomic(dir / "r.ply", "half");
    }
    EXPECT_EQ(test::read_bytes(dir / "r.json"), "json");
    EXPECT_FALSE(fs::exists(dir / "r.ply"));
    EXPECT_EQ(entries(dir), 2u);
}

TEST(OutputBatch, BelongsToItsThreadAndWorkersJoinIt)
{
    const fs::path dir = test::temp_dir();
    {
        OutputBatch run;
        write_file_atomic(dir / "run.json", "run");
        EXPECT_EQ(OutputBatch::current(), &run);
        std::thread([&] {
            // Another thread (the GUI's worker) writes at once, or into a batch of its own.
            EXPECT_EQ(OutputBatch::current(), nullptr);
            write_file_atomic(dir / "now.txt", "now");
            {
                OutputBatch other;
                write_file_atomic(dir / "dropped.txt", "never committed");
            }
            // A worker of the run joins the run's batch.
            OutputBatch::Join join(&run);
            write_file_atomic(dir / "figure.png", "png");
        }).join();
        EXPECT_EQ(test::read_bytes(dir / "now.txt"), "now");
        EXPECT_FALSE(fs::exists(dir / "dropped.txt"));
        EXPECT_FALSE(fs::exists(dir / "figure.png"));
        {
            OutputBatch inner;  // its own set, committed on its own
            write_file_atomic(dir / "inner.txt", "inner");
            inner.commit();
        }
        EXPECT_EQ(test::read_bytes(dir / "inner.txt"), "inner");
        EXPECT_EQ(OutputBatch::current(), &run);  // the outer batch is current again
        EXPECT_FALSE(fs::exists(dir / "run.json"));
        run.commit();
    }
    EXPECT_EQ(OutputBatch::current(), nullptr);
    EXPECT_EQ(test::read_bytes(dir / "run.json"), "run");
    EXPECT_EQ(test::read_bytes(dir / "figure.png"), "png");
    EXPECT_EQ(entries(dir), 4u);  // no temporary left
}

TEST(OutputBatch, AFailingDeviceFailsBeforeAnyFileIsReplaced)
{
    if (!fs::exists("/dev/full")) {
        GTEST_SKIP() << "no /dev/full on this machine";
    }
    const fs::path dir = test::temp_dir();
    write_file_atomic(dir / "r.json", "old");
    std::string what;
    {
        OutputBatch batch;
        write_file_atomic(dir / "r.json", "new");
        write_file_atomic(dir / "r.csv", "new");
        write_file_atomic("/dev/full", "report");
        what = message_of([&] { batch.commit(); });
    }
    EXPECT_NE(what.find("/dev/full"), std::string::npos) << what;
    EXPECT_NE(what.find("No space left"), std::string::npos) << what;
    EXPECT_EQ(test::read_bytes(dir / "r.json"), "old");
    EXPECT_FALSE(fs::exists(dir / "r.csv"));
    EXPECT_EQ(entries(dir), 1u);
}

TEST(OutputBatch, SigtermRemovesTheTemporaryFiles)
{
    const fs::path dir = test::temp_dir();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        remove_temporary_outputs_on_signals();
        OutputBatch batch;
        write_file_atomic(dir / "big.csv", std::string(1 << 20, 'x'));
        ::raise(SIGTERM);
        ::_exit(3);  // not reached: the handler ends the process by the signal
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(entries(dir), 0u);
}

TEST(CheckOutputs, RefusesInputsOtherOutputsAndBadFolders)
{
    const fs::path dir = test::temp_dir();
    const std::string in = (dir / "c.off").string();
    write_file_atomic(in, "OFF\n");
    fs::create_symlink(in, dir / "link.off");
    fs::create_hard_link(in, dir / "hard.off");
    const std::vector<InputSource> inputs{{"BASE", in}, {"OTHER", "gen:torus"}};
    auto refused = [&](std::vector<OutputTarget> outs, const std::string& part) {
        const std::string what = message_of([&] { check_outputs(inputs, outs); });
        EXPECT_NE(what.find(part), std::string::npos) << "'" << what << "' lacks '" << part << "'";
    };
    refused({{"--csv", in}}, "is the input BASE");
    refused({{"--csv", (dir / "link.off").string()}}, "is the input BASE");
    refused({{"--csv", (dir / "hard.off").string()}}, "is the input BASE");
    refused({{"--report", (dir / "x").string()}, {"--csv", (dir / "x").string()}},
            "are the same file");
    refused({{"--report", (dir / "." / "y").string()}, {"--csv", (dir / "y").string()}},
            "are the same file");
    refused({{"--report", ""}}, "empty");
    refused({{"--report", (dir / "missing" / "r.json").string()}}, "does not exist");
    refused({{"--report", dir.string()}}, "is a folder");
    refused({{"--report", "-", false, true}, {"--csv", "-", false, true}}, "standard output");
    refused({{"--fields", "-"}}, "cannot be '-'");
    refused({{"--images", in, true}}, "not a folder");
    ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
    refused({{"--report", (dir / "fifo").string()}}, "FIFO");
    EXPECT_NO_THROW(check_outputs(inputs, {{"--report", (dir / "r.json").string()},
                                           {"--csv", "-", false, true},
                                           {"--images", (dir / "new").string(), true},
                                           {"--fields", "/dev/null"}}));
    if (::geteuid() != 0) {
        fs::create_directory(dir / "ro");
        fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
        refused({{"--report", (dir / "ro" / "r.json").string()}}, "Permission denied");
    }
}

TEST(EscapeControl, NewlinesCannotForgeLines)
{
    EXPECT_EQ(escape_control("a\nb\rc\x1b[1m"), "a\\nb\\rc\\x1b[1m");
    EXPECT_EQ(escape_control("plain / name.off"), "plain / name.off");
}

namespace meshdiff {
namespace {

//! Bytes that compress poorly and are not periodic: a simple LCG's high bytes.
std::string noise(std::size_t n)
{
    std::string s(n, '\0');
    std::uint64_t x = 88172645463325252ull;
    for (auto& c : s) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        c = static_cast<char>(x >> 56);
    }
    return s;
}

TEST(WriteFileAtomicStreamed, PiecesGiveTheSameFileAndGzipRoundTrips)
{
    const auto dir = test::temp_dir();
    const std::string data = noise(3'000'000) + std::string(2'000'000, 'a');
    auto produce = [&](ByteSink& out) {
        // Pieces of every size, below and above the file sink's 1 MiB buffer.
        std::size_t at = 0;
        for (std::size_t n = 1; at < data.size(); n = n * 3 + 7) {
            const std::size_t take = std::min(n, data.size() - at);
            out.append(std::string_view(data).substr(at, take));
            at += take;
        }
    };
    write_file_atomic(dir / "plain.bin", produce);
    EXPECT_EQ(test::read_bytes(dir / "plain.bin"), data);
    write_file_atomic(dir / "packed.bin.gz", produce);
    EXPECT_LT(fs::file_size(dir / "packed.bin.gz"), data.size());
    EXPECT_EQ(read_file(dir / "packed.bin.gz"), data);
    // The one-string gzip is the same stream.
    EXPECT_EQ(gunzip(gzip(data), "x"), data);
    EXPECT_EQ(gunzip(gzip(""), "x"), "");
}

TEST(WriteFileAtomicStreamed, AProducerThatThrowsLeavesTheOldFileAndNoTemporary)
{
    const auto dir = test::temp_dir();
    write_file_atomic(dir / "out.txt", std::string_view("old"));
    for (const char* name : {"out.txt", "new.txt", "new.txt.gz"}) {
        EXPECT_THROW(write_file_atomic(dir / name,
                                       [](ByteSink& out) {
                                           out.append(std::string(3 << 20, 'x'));
                                           throw IOError("disk on fire");
                                       }),
                     IOError);
    }
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        names.push_back(e.path().filename().string());
    }
    EXPECT_EQ(names, std::vector<std::string>{"out.txt"});
    EXPECT_EQ(test::read_bytes(dir / "out.txt"), "old");
}

}  // namespace
}  // namespace meshdiff

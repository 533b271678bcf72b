// SPDX-License-Identifier: MIT
#include "meshdiff/registry.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "meshdiff/mesh_io.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

bool has_error(const Registry& reg, const std::string& file_part, const std::string& reason_part)
{
    return std::any_of(reg.load_errors().begin(), reg.load_errors().end(), [&](const LoadError& e) {
        return e.path.find(file_part) != std::string::npos &&
               e.reason.find(reason_part) != std::string::npos;
    });
}

struct LoadedRegistry : ::testing::Test
{
    void SetUp() override
    {
        reg.load_directory(test::plugin_dir());
        ASSERT_TRUE(reg.load_errors().empty())
            << reg.load_errors()[0].path << ": " << reg.load_errors()[0].reason;
        ASSERT_NE(reg.try_find(ComponentKind::Reader, "off"), nullptr);
        reg.load_directory(test::fixture_dir());
    }
    Registry reg;
};

}  // namespace

TEST_F(LoadedRegistry, NotALibraryIsReportedWithItsPath)
{
    EXPECT_TRUE(has_error(reg, "fixture.not_a_library.so", "not a loadable library"));
}

TEST_F(LoadedRegistry, MissingEntrySymbolIsReported)
{
    EXPECT_TRUE(has_error(reg, "fixture.no_entry.so", "no entry point"));
}

TEST_F(LoadedRegistry, WrongAbiVersionIsRefusedBeforeRegistering)
{
    EXPECT_TRUE(has_error(reg, "fixture.bad_abi.so", "wrong ABI"));
    EXPECT_EQ(reg.try_find(ComponentKind::Reader, "fixture_any"), nullptr);
}

TEST_F(LoadedRegistry, ThrowingRegisterRejectsTheWholeLibrary)
{
    EXPECT_TRUE(has_error(reg, "fixture.throwing.so", "fixture refuses to register"));
    EXPECT_EQ(reg.try_find(ComponentKind::Reader, "fixture_partial"), nullptr);
}

TEST_F(LoadedRegistry, DuplicateIdIsRejectedAndTheRestOfTheLibraryLoads)
{
    EXPECT_TRUE(has_error(reg, "fixture.duplicate.so", "reader.off: duplicate id"));
    EXPECT_NE(reg.try_find(ComponentKind::Reader, "fixture_unique"), nullptr);
    // The first reader.off (the real one) is still the one in use.
    EXPECT_NE(reg.origin(reg.find(ComponentKind::Reader, "off")).find("reader.off.so"),
              std::string::npos);
}

TEST_F(LoadedRegistry, BadMetadataIsRejectedPerComponent)
{
    EXPECT_TRUE(has_error(reg, "fixture.bad_metadata.so",
                          "reader.fixture_range: parameter alpha: bad default"));
    EXPECT_TRUE(has_error(reg, "fixture.bad_metadata.so",
                          "reader.fixture_help: parameter alpha: empty help"));
    EXPECT_TRUE(has_error(reg, "fixture.bad_metadata.so",
                          "reader.fixture_keys: parameter alpha: duplicate key"));
    EXPECT_EQ(reg.try_find(ComponentKind::Reader, "fixture_range"), nullptr);
    EXPECT_NE(reg.try_find(ComponentKind::Reader, "fixture_good"), nullptr);
}

TEST_F(LoadedRegistry, EveryFixtureFailureIsOneEntryAndGoodPluginsStillWork)
{
    // not_a_library, no_entry, bad_abi, throwing, duplicate, 3 x bad metadata, null_entry,
    // undefined_symbol.
    EXPECT_EQ(reg.load_errors().size(), 10u);
    const auto mesh = load_mesh(reg, (test::test_data_dir() / "tetrahedron.off").string());
    EXPECT_EQ(mesh.n_faces(), 4u);
}

TEST(Registry, FindAcceptsFullIdAndShortName)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    EXPECT_EQ(&reg.find(ComponentKind::Reader, "reader.off"),
              &reg.find(ComponentKind::Reader, "off"));
    EXPECT_THROW(reg.find(ComponentKind::Metric, "off"), Error);
    try {
        reg.find(ComponentKind::Reader, "nosuch");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("known:"), std::string::npos);
    }
}

TEST(Registry, ReaderForLooksThroughGzAndCase)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    EXPECT_EQ(reg.reader_for("a/b/Cow.OFF.gz").id, "reader.off");
    EXPECT_THROW(reg.reader_for("x.xyz"), IOError);
}

TEST(Registry, InvokeTagsExceptionsWithTheComponentId)
{
    ComponentInfo info{.id = "metric.demo"};
    try {
        Registry::invoke(info, []() -> int { throw IOError("bad.off:3: broken"); });
        FAIL();
    } catch (const IOError& e) {
        EXPECT_STREQ(e.what(), "metric.demo: bad.off:3: broken");
    }
    try {
        Registry::invoke(info, []() -> int { throw std::runtime_error("plain"); });
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "metric.demo: plain");
    }
    EXPECT_THROW(Registry::invoke(info, []() -> int { throw Cancelled(); }), Cancelled);
}

TEST(Registry, ParamsForAppliesOnlyThisComponentsOverrides)
{
    ComponentInfo info{.id = "metric.demo",
                       .kind = ComponentKind::Metric,
                       .params = {{.key = "samples",
                                   .label = "Samples",
                                   .help = "h",
                                   .type = ParamType::Int,
                                   .default_value = std::int64_t{10},
                                   .min = 1.0}}};
    auto set = Registry::params_for(info, {{"demo.samples", "20"}, {"other.samples", "5"}});
    EXPECT_EQ(set.get<std::int64_t>("samples"), 20);
    set = Registry::params_for(info, {{"metric.demo.samples", "30"}});
    EXPECT_EQ(set.get<std::int64_t>("samples"), 30);
    EXPECT_THROW(Registry::params_for(info, {{"demo.samples", "0"}}), ParamError);
    EXPECT_THROW(Registry::params_for(info, {{"demo.nokey", "1"}}), ParamError);
}

TEST(Registry, KindFilterSkipsFilesNamedForOtherKindsOnly)
{
    // A compare loads readers, writers and metrics only: simplifier.* and mapping.* files are
    // not even opened; files named otherwise (the fixtures) still load and report their errors.
    Registry reg;
    reg.load_directory(test::plugin_dir(),
                       {ComponentKind::Reader, ComponentKind::Writer, ComponentKind::Metric});
    reg.load_directory(test::fixture_dir(), {ComponentKind::Reader});
    EXPECT_NE(reg.try_find(ComponentKind::Reader, "ply"), nullptr);
    EXPECT_NE(reg.try_find(ComponentKind::Metric, "distance"), nullptr);
    EXPECT_TRUE(reg.components(ComponentKind::Simplifier).empty());
    EXPECT_TRUE(reg.components(ComponentKind::Mapping).empty());
    EXPECT_TRUE(has_error(reg, "fixture.not_a_library.so", "not a loadable library"));
    Registry all;
    all.load_directory(test::plugin_dir());
    EXPECT_FALSE(all.components(ComponentKind::Simplifier).empty());
    EXPECT_FALSE(all.components(ComponentKind::Mapping).empty());
    EXPECT_EQ(all.components(ComponentKind::Metric).size(),
              reg.components(ComponentKind::Metric).size());
}

TEST(Registry, KindOfIdReadsTheKindPrefixOnly)
{
    EXPECT_EQ(kind_of_id("simplifier.draco.so"), ComponentKind::Simplifier);
    EXPECT_EQ(kind_of_id("metric.distance.mode"), ComponentKind::Metric);
    EXPECT_EQ(kind_of_id("writer.ply"), ComponentKind::Writer);
    EXPECT_EQ(kind_of_id("quadric.schedule"), std::nullopt);  // a short name
    EXPECT_EQ(kind_of_id("fixture.bad_abi.so"), std::nullopt);
    EXPECT_EQ(kind_of_id("metric"), std::nullopt);
    EXPECT_EQ(kind_of_id("metrics.x"), std::nullopt);
}

TEST_F(LoadedRegistry, NullEntryPointAndDlerrorTextAreReported)
{
    // A null meshdiff_register_v1 was called without a check; every dlopen failure said "Bad
    // file descriptor" instead of dlerror()'s text.
    EXPECT_TRUE(has_error(reg, "fixture.null_entry.so",
                          "the entry point meshdiff_register_v1 is a null pointer"));
    EXPECT_TRUE(has_error(reg, "fixture.undefined_symbol.so",
                          "undefined symbol: meshdiff_fixture_missing_symbol"));
    EXPECT_TRUE(has_error(reg, "fixture.not_a_library.so", "not a loadable library: not an ELF"));
    for (const LoadError& e : reg.load_errors()) {
        EXPECT_EQ(e.reason.find("Bad file descriptor"), std::string::npos) << e.reason;
    }
}

TEST(Registry, TruncatedLibraryIsRefusedBeforeDlopen)
{
    // A truncated ELF named like a plugin died of SIGBUS inside dlopen.
    const fs::path dir = test::temp_dir();
    const std::string whole = test::read_bytes(test::plugin_dir() / "reader.ply.so");
    for (const double part : {0.9, 0.5, 0.01}) {
        const fs::path cut = dir / ("reader.cut" + std::to_string(int(part * 100)) + ".so");
        write_file_atomic(cut, whole.substr(0, static_cast<std::size_t>(whole.size() * part)));
        Registry reg;
        reg.load_library(cut);
        ASSERT_EQ(reg.load_errors().size(), 1u) << part;
        EXPECT_NE(reg.load_errors()[0].reason.find("not a loadable library: "), std::string::npos);
        EXPECT_TRUE(reg.load_errors()[0].reason.find("truncated") != std::string::npos ||
                    reg.load_errors()[0].reason.find("not an ELF") != std::string::npos)
            << reg.load_errors()[0].reason;
    }
}

TEST(Registry, PluginsThatCrashHangOrExitWhileLoadingAreSkippedByThePreflight)
{
    const fs::path cache = test::temp_dir();
    const char* old_cache = std::getenv("XDG_CACHE_HOME");
    const std::string restore = old_cache ? old_cache : "";
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    setenv("MESHDIFF_PREFLIGHT_TIMEOUT_S", "1", 1);
    const fs::path unsafe = test::fixture_dir().parent_path() / "unsafe_plugins";
    auto expect_all_skipped = [&](Registry& reg) {
        EXPECT_EQ(reg.load_errors().size(), 3u);
        EXPECT_TRUE(has_error(reg, "fixture.crashing.so",
                              "crashed while loading in a pre-flight process (SIGSEGV"));
        EXPECT_TRUE(has_error(reg, "fixture.hanging.so", "hung while loading"));
        EXPECT_TRUE(has_error(reg, "fixture.exiting.so", "exit status 3"));
    };
    {
        Registry reg;
        reg.load_directory(unsafe);  // this process survives all three
        expect_all_skipped(reg);
    }
    EXPECT_TRUE(fs::exists(cache / "meshdiff" / "plugin-preflight-v1.tsv"));
    // The verdicts are cached by path, size, mtime and inode: the next load pays no time limit.
    const auto start = std::chrono::steady_clock::now();
    {
        Registry reg;
        reg.load_directory(unsafe);
        expect_all_skipped(reg);
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
    // No usable cache: a pre-flight in each process, never a failure.
    setenv("XDG_CACHE_HOME", "/proc/no/such/folder", 1);
    {
        Registry reg;
        reg.load_directory(unsafe);
        expect_all_skipped(reg);
    }
    if (old_cache) {
        setenv("XDG_CACHE_HOME", restore.c_str(), 1);
    } else {
        unsetenv("XDG_CACHE_HOME");
    }
    unsetenv("MESHDIFF_PREFLIGHT_TIMEOUT_S");
}

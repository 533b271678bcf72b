// SPDX-License-Identifier: MIT
// The contract kit itself: it passes a plugin that keeps the contract and fails, with the
// reason, one that does not (a simplifier that ignores its bound, broken libraries).
#include <filesystem>

#include <gtest/gtest.h>

#include "meshdiff/engine/plugin_check.h"
#include "test_support.h"

namespace {

using namespace meshdiff;
using engine::PluginCheck;

const PluginCheck* find(const engine::PluginCheckReport& r, const std::string& name)
{
    for (const auto& c : r.checks) {
        if (c.name == name) {
            return &c;
        }
    }
    return nullptr;
}

}  // namespace

TEST(PluginCheck, AMetricThatKeepsTheContractPasses)
{
    const auto r =
        engine::check_plugin(test::plugin_dir() / "metric.distance.so", {.large = false});
    EXPECT_TRUE(r.passed()) << engine::format_plugin_check(r);
    ASSERT_NE(find(r, "a mesh against itself gives 0"), nullptr);
    EXPECT_EQ(find(r, "a mesh against itself gives 0")->outcome, PluginCheck::Outcome::Passed);
}

TEST(PluginCheck, ASimplifierThatIgnoresItsBoundFails)
{
    const auto lib =
        test::fixture_dir().parent_path() / "kit_plugins" / "simplifier.fixture_lax.so";
    const auto r = engine::check_plugin(lib, {.large = false});
    EXPECT_FALSE(r.passed());
    const PluginCheck* max_error = find(r, "max-error target honoured or refused");
    ASSERT_NE(max_error, nullptr);
    EXPECT_EQ(max_error->outcome, PluginCheck::Outcome::Failed);
    EXPECT_NE(max_error->detail.find("the bound is ignored"), std::string::npos)
        << max_error->detail;
    // Half of the faces for a 10 % target is outside the default 5 %.
    const PluginCheck* faces = find(r, "target face count 2048 (10 %) honoured or refused");
    ASSERT_NE(faces, nullptr);
    EXPECT_EQ(faces->outcome, PluginCheck::Outcome::Failed);
    EXPECT_NE(faces->detail.find("10240 faces for a target of 2048"), std::string::npos)
        << faces->detail;
    // What it does keep: a valid output, the input untouched.
    EXPECT_EQ(find(r, "the input is not changed")->outcome, PluginCheck::Outcome::Passed);
}

TEST(PluginCheck, ABrokenLibraryFailsWithTheRegistrysReason)
{
    const auto r = engine::check_plugin(test::fixture_dir() / "fixture.bad_abi.so");
    EXPECT_FALSE(r.passed());
    ASSERT_FALSE(r.checks.empty());
    EXPECT_EQ(r.checks.front().outcome, PluginCheck::Outcome::Failed);
    EXPECT_NE(r.checks.front().detail.find("wrong ABI"), std::string::npos)
        << r.checks.front().detail;
    const auto missing = engine::check_plugin(test::fixture_dir() / "no_such.so");
    EXPECT_FALSE(missing.passed());
    EXPECT_EQ(missing.checks.front().detail, "no such file");
}

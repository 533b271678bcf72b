// SPDX-License-Identifier: MIT
// The plugin contract kit for GoogleTest: one line in a plugin's test runs every check that
// `meshdiff check-plugin` runs (meshdiff/engine/plugin_check.h) and fails the test with the
// reason of each failed check. Link meshdiff::testing (the engine and GTest::gtest).
//
//   TEST(NormalAngle, PassesTheContract) { meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
//   }
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "meshdiff/engine/plugin_check.h"

namespace meshdiff::testing {

//! Runs the kit on `library` and adds one GoogleTest failure per failed check (and one when
//! the library registers nothing). \return the report, for further assertions.
inline engine::PluginCheckReport expect_plugin_contract(
    const std::filesystem::path& library, const engine::PluginCheckOptions& options = {})
{
    engine::PluginCheckReport report = engine::check_plugin(library, options);
    for (const auto& c : report.checks) {
        if (c.outcome == engine::PluginCheck::Outcome::Failed) {
            ADD_FAILURE() << c.component << ": " << c.name << ": " << c.detail;
        }
    }
    EXPECT_TRUE(report.passed()) << engine::format_plugin_check(report);
    return report;
}

}  // namespace meshdiff::testing

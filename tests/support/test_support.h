// SPDX-License-Identifier: MIT
// Shared helpers for the tests: where the real meshes and plugins are.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace meshdiff::test {

//! `MESHDIFF_DATA`, else `<source>/../shared/data`; empty when neither exists.
std::filesystem::path shared_data_dir();
//! The build tree's plugin folder (where the MODULEs land).
std::filesystem::path plugin_dir();
//! The repository's tests/data folder.
std::filesystem::path test_data_dir();
//! The folder of the deliberately broken fixture plugins.
std::filesystem::path fixture_dir();
//! The built `meshdiff` executable.
std::filesystem::path cli_path();
//! A fresh empty temporary folder, unique per test.
std::filesystem::path temp_dir();
//! Whole file as bytes. \throw std::runtime_error.
std::string read_bytes(const std::filesystem::path& path);

} // namespace meshdiff::test

//! Skips the test with a message when a file of ../shared/data is absent.
#define MESHDIFF_REQUIRE_DATA(name)                                                              \
    const std::filesystem::path data_path_ = ::meshdiff::test::shared_data_dir() / (name);       \
    if (::meshdiff::test::shared_data_dir().empty() || !std::filesystem::exists(data_path_)) {   \
        GTEST_SKIP() << "real mesh " << (name) << " not found (set MESHDIFF_DATA)";              \
    }

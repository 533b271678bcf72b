// SPDX-License-Identifier: MIT
// Shared helpers for the tests: where the real meshes and plugins are.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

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
//! The folder of the working fixture metric (metric.fixture_normal_deviation).
std::filesystem::path fixture_metric_dir();
//! The built `meshdiff` executable.
std::filesystem::path cli_path();
//! A fresh empty temporary folder, unique per test.
std::filesystem::path temp_dir();
//! Whole file as bytes. \throw std::runtime_error.
std::string read_bytes(const std::filesystem::path& path);

//! Every file under tests/data/bad (or its sub-folder `format`), sorted; READMEs left out.
std::vector<std::filesystem::path> bad_files(const std::string& format = "");

//! \brief Runs `load`, which must throw IOError or InvalidInputError whose one-line message
//! names `path` and a position (":LINE:" or "vertex N", "face N", "byte N", ...). Adds a
//! GoogleTest failure otherwise.
void expect_located_error(const std::function<void()>& load, const std::string& path);

//! \brief Runs `fn`, which must throw E, and returns the message; a GoogleTest failure (and an
//! empty string) when it throws another type or nothing.
template <class E, class F>
std::string error_message(F&& fn)
{
    try {
        fn();
    } catch (const E& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no exception";
    return {};
}

//! A GoogleTest parameter name made of the letters and digits of `text` ('_' for the rest).
std::string param_name(std::string text);

}  // namespace meshdiff::test

//! Skips the test with a message when a file of ../shared/data is absent.
#define MESHDIFF_REQUIRE_DATA(name)                                                            \
    const std::filesystem::path data_path_ = ::meshdiff::test::shared_data_dir() / (name);     \
    if (::meshdiff::test::shared_data_dir().empty() || !std::filesystem::exists(data_path_)) { \
        GTEST_SKIP() << "real mesh " << (name) << " not found (set MESHDIFF_DATA)";            \
    }

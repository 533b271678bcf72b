// SPDX-License-Identifier: MIT
#include "test_support.h"

#include "meshdiff/errors.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace meshdiff::test {

namespace fs = std::filesystem;

fs::path shared_data_dir()
{
    if (const char* env = std::getenv("MESHDIFF_DATA"); env && *env) {
        return fs::is_directory(env) ? fs::path(env) : fs::path();
    }
    const fs::path p = fs::path(MESHDIFF_TEST_SOURCE_DIR) / ".." / "shared" / "data";
    return fs::is_directory(p) ? fs::canonical(p) : fs::path();
}

fs::path plugin_dir()
{
    return MESHDIFF_TEST_PLUGIN_DIR;
}
fs::path test_data_dir()
{
    return fs::path(MESHDIFF_TEST_SOURCE_DIR) / "tests" / "data";
}
fs::path fixture_dir()
{
    return MESHDIFF_TEST_FIXTURE_DIR;
}
fs::path fixture_metric_dir()
{
    return fs::path(MESHDIFF_TEST_FIXTURE_DIR).parent_path() / "metric_plugins";
}
fs::path cli_path()
{
    return MESHDIFF_TEST_CLI;
}

fs::path temp_dir()
{
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "tmp";
    for (auto& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            c = '_';
        }
    }
    const fs::path p = fs::temp_directory_path() / ("meshdiff_test_" + std::to_string(::getpid()) +
                                                    "_" + name + "_" + std::to_string(counter++));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

std::string read_bytes(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::runtime_error("cannot open " + path.string());
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<fs::path> bad_files(const std::string& format)
{
    std::vector<fs::path> files;
    const fs::path root = test_data_dir() / "bad" / format;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_regular_file() && e.path().filename() != "README.md") {
            files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void expect_located_error(const std::function<void()>& load, const std::string& path)
{
    static const std::regex location(
        R"(:[0-9]+:|\b(vertex|face|element|triangle|facet|byte|polygon|strip|index) [0-9]+)");
    try {
        load();
        ADD_FAILURE() << path << ": loaded without an error";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_TRUE(dynamic_cast<const IOError*>(&e) || dynamic_cast<const InvalidInputError*>(&e))
            << path << ": wrong exception type: " << what;
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_TRUE(std::regex_search(what, location)) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
}

std::string param_name(std::string text)
{
    for (auto& c : text) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            c = '_';
        }
    }
    return text;
}

}  // namespace meshdiff::test

// SPDX-License-Identifier: MIT
#include "test_support.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <fstream>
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

fs::path plugin_dir() { return MESHDIFF_TEST_PLUGIN_DIR; }
fs::path test_data_dir() { return fs::path(MESHDIFF_TEST_SOURCE_DIR) / "tests" / "data"; }
fs::path fixture_dir() { return MESHDIFF_TEST_FIXTURE_DIR; }
fs::path cli_path() { return MESHDIFF_TEST_CLI; }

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
    const fs::path p = fs::temp_directory_path() /
                       ("meshdiff_test_" + std::to_string(::getpid()) + "_" + name + "_" +
                        std::to_string(counter++));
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

} // namespace meshdiff::test

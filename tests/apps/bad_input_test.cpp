// SPDX-License-Identifier: MIT
// Every file of tests/data/bad must give one clear error: an IOError or InvalidInputError that
// names the file and a position, and `meshdiff info FILE` must exit 1 with exactly that one line.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> bad_files()
{
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(test::test_data_dir() / "bad")) {
        if (e.is_regular_file() && e.path().filename() != "README.md") {
            files.push_back(e.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// ":12:" (a line) or "vertex 3", "face 7", "element 2", "triangle 9", "facet 1", "byte 80".
const std::regex location(R"(:[0-9]+:|\b(vertex|face|element|triangle|facet|byte|polygon|strip|index) [0-9]+)");

class BadInput : public ::testing::TestWithParam<fs::path>
{
};

} // namespace

TEST_P(BadInput, ReaderThrowsOneClearError)
{
    static Registry reg;
    static bool loaded = (reg.load_directory(test::plugin_dir()), true);
    ASSERT_TRUE(loaded);
    const std::string path = GetParam().string();
    try {
        load_mesh(reg, path);
        ADD_FAILURE() << path << ": loaded without an error";
    } catch (const IOError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_TRUE(std::regex_search(what, location)) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_TRUE(std::regex_search(what, location)) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": wrong exception type: " << e.what();
    }
}

TEST_P(BadInput, CliExitsOneWithOneLine)
{
    const fs::path dir = test::temp_dir();
    const std::string cmd = "'" + test::cli_path().string() + "' info '" + GetParam().string() +
                            "' >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 1);
    const std::string err = test::read_bytes(dir / "err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("meshdiff: error: ", 0), 0u) << err;
    EXPECT_TRUE(test::read_bytes(dir / "out").empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                             std::string name = info.param.parent_path().filename().string() +
                                                "_" + info.param.filename().string();
                             for (auto& c : name) {
                                 if (!std::isalnum(static_cast<unsigned char>(c))) {
                                     c = '_';
                                 }
                             }
                             return name;
                         });

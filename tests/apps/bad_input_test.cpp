// SPDX-License-Identifier: MIT
// Every file of tests/data/bad must give one clear error: an IOError or InvalidInputError that
// names the file and a position, and `meshdiff info FILE` must exit 1 with exactly that one line.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

namespace {

class BadInput : public ::testing::TestWithParam<fs::path>
{
};

}  // namespace

TEST_P(BadInput, ReaderThrowsOneClearError)
{
    static Registry reg;
    static bool loaded = (reg.load_directory(test::plugin_dir()), true);
    ASSERT_TRUE(loaded);
    const std::string path = GetParam().string();
    test::expect_located_error([&] { load_mesh(reg, path); }, path);
}

TEST_P(BadInput, CliExitsOneWithOneLine)
{
    const fs::path dir = test::temp_dir();
    // note: appended piece by piece; GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
    std::string cmd;
    for (const std::string& part :
         {std::string("'"), test::cli_path().string(), std::string("' info '"), GetParam().string(),
          std::string("' >'"), (dir / "out").string(), std::string("' 2>'"), (dir / "err").string(),
          std::string("'")}) {
        cmd += part;
    }
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 1);
    const std::string err = test::read_bytes(dir / "err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("meshdiff: error: ", 0), 0u) << err;
    EXPECT_TRUE(test::read_bytes(dir / "out").empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(test::bad_files()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                             return test::param_name(info.param.parent_path().filename().string() +
                                                     "_" + info.param.filename().string());
                         });

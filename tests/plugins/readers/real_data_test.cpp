// SPDX-License-Identifier: MIT
// Every real mesh of ../shared/data loads through the registry with the counts of SOURCES.md
// (STL: after welding; tristrips: after decoding; polygon files: polygons before triangulation).
#include <gtest/gtest.h>

#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "test_support.h"

using namespace meshdiff;

namespace {

struct Expected
{
    const char* file;
    std::size_t vertices;
    std::size_t polygons;
    friend std::ostream& operator<<(std::ostream& os, const Expected& e)
    {
        return os << e.file << " (" << e.vertices << " V, " << e.polygons << " F)";
    }
};

// clang-format off
const Expected sources[] = {
    {"cow.off", 2903, 5804},            {"cow.ply", 2903, 5804},
    {"cow_burkardt.ply", 2903, 5804},   {"bun_zipper.ply", 35947, 69451},
    {"bun_zipper_res2.ply", 8171, 16301}, {"bun_zipper_res3.ply", 1889, 3851},
    {"bun_zipper_res4.ply", 453, 948},  {"fandisk.off", 7229, 14454},
    {"armadillo.obj", 43243, 86482},    {"fertility.off", 4494, 9000},
    {"rocker-arm.off", 10044, 20088},   {"torus.off", 1000, 2000},
    {"camelhead.off", 11381, 22704},    {"beetle.off", 19887, 38656},
    {"horse.ply", 48485, 96966},        {"igea.ply", 134345, 268686},
    {"footbones.ply", 2154, 4204},      {"Wuson.wrl", 3205, 3732},
    {"Spider_binary.stl", 722, 1368},   {"indexedFaceSet.iv", 16, 12},
    {"tet.iv", 4, 4},                   {"bird.iv", 47, 38},
};
// clang-format on

class RealData : public ::testing::TestWithParam<Expected>
{
};

}  // namespace

TEST_P(RealData, LoadsWithTheCountsOfSources)
{
    MESHDIFF_REQUIRE_DATA(GetParam().file);
    static Registry reg;
    static bool loaded = (reg.load_directory(test::plugin_dir()), true);
    ASSERT_TRUE(loaded);
    const TriangleMesh m = load_mesh(reg, data_path_.string());
    EXPECT_EQ(m.n_vertices(), GetParam().vertices);
    EXPECT_EQ(m.source_polygons ? m.source_polygons : m.n_faces(), GetParam().polygons);
}

TEST(RealDataGz, CompressedCopyLoadsTheSame)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const auto dir = test::temp_dir();
    write_file_atomic(dir / "fandisk.off.gz", test::read_bytes(data_path_));
    const auto a = load_mesh(reg, data_path_.string());
    const auto b = load_mesh(reg, (dir / "fandisk.off.gz").string());
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.faces, b.faces);
}

INSTANTIATE_TEST_SUITE_P(Sources, RealData, ::testing::ValuesIn(sources),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                             return test::param_name(info.param.file);
                         });

// SPDX-License-Identifier: MIT
#include "topology.h"

#include <gtest/gtest.h>

#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "mesh_checks.h"
#include "test_support.h"

using namespace meshdiff;
using topology::count_topology;

TEST(Topology, AnalyticShapes)
{
    const auto s = count_topology(shapes::icosphere(1, 3));
    EXPECT_EQ(s.edges, 1920u);
    EXPECT_EQ(s.euler_characteristic, 2);
    EXPECT_EQ(s.genus, 0);
    EXPECT_EQ(s.boundary_loops, 0u);
    const auto t = count_topology(shapes::torus());
    EXPECT_EQ(t.euler_characteristic, 0);
    EXPECT_EQ(t.genus, 1);
    const auto p = count_topology(shapes::plane_grid(4, 3));
    EXPECT_EQ(p.boundary_loops, 1u);
    EXPECT_EQ(p.boundary_edges, 14u);
    EXPECT_EQ(p.closed_components, 0u);
    EXPECT_EQ(p.euler_characteristic, 1);
}

TEST(Topology, DefectsAreCounted)
{
    TriangleMesh m = shapes::plane_grid(2, 2);
    m.positions.push_back({5, 5, 5});  // unreferenced
    m.faces.push_back({0, 1, 1});      // repeated corner
    m.faces.push_back({0, 1, 3});      // edge 0-1 now has three faces
    // A second square touching the grid in one vertex only (a pinch).
    const auto n = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({-1, -1, 0});
    m.positions.push_back({0, -1, 0});
    m.faces.push_back({0, n, n + 1});
    const auto t = count_topology(m);
    EXPECT_EQ(t.unreferenced_vertices, 1u);
    EXPECT_EQ(t.degenerate_faces, 1u);
    EXPECT_EQ(t.non_manifold_edges, 1u);
    EXPECT_GE(t.non_manifold_vertices, 2u);
}

TEST(Topology, SpheresTouchingAtAVertexHaveGenusZero)
{
    TriangleMesh a = shapes::icosphere(1, 1);
    const TriangleMesh b = shapes::icosphere(1, 1);
    const auto offset = static_cast<std::uint32_t>(a.positions.size());
    // Translate b so that its vertex 0 lands on a's vertex 3, then share that vertex.
    const Vec3 shift = a.positions[3] - b.positions[0] * -1.0;
    for (Vec3 p : b.positions) {
        a.positions.push_back(-1.0 * p + shift);
    }
    for (Face f : b.faces) {
        Face g{f[0] + offset, f[2] + offset, f[1] + offset};
        for (auto& v : g) {
            v = v == offset ? 3 : v;
        }
        a.faces.push_back(g);
    }
    const auto t = count_topology(a);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.non_manifold_vertices, 1u);
    EXPECT_EQ(t.closed_components, 2u);
    EXPECT_EQ(t.genus, 0);
}

TEST(Topology, TwoCubesAreTwoComponents)
{
    TriangleMesh a = shapes::cube(1, 2);
    const TriangleMesh b = shapes::cube(1, 2);
    const auto offset = static_cast<std::uint32_t>(a.positions.size());
    for (Vec3 p : b.positions) {
        a.positions.push_back(p + Vec3{3, 0, 0});
    }
    for (Face f : b.faces) {
        a.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
    }
    const auto t = count_topology(a);
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.closed_components, 2u);
    EXPECT_EQ(t.euler_characteristic, 4);
    EXPECT_EQ(t.genus, 0);
}

namespace {

struct Expected
{
    const char* file;
    long boundary_edges, boundary_loops, nm_edges, nm_vertices, components, genus;
    friend std::ostream& operator<<(std::ostream& os, const Expected& e) { return os << e.file; }
};

// SOURCES.md; genus -1 = not a closed manifold there (not checked).
// clang-format off
const Expected sources[] = {
    {"cow.off", 0, 0, 0, 1, 1, 0},
    {"bun_zipper.ply", 223, 5, 0, 0, 1, -1},
    {"bun_zipper_res2.ply", 123, 5, 150, 224, 1, -1},
    {"bun_zipper_res3.ply", 60, 4, 141, 191, 1, -1},
    {"bun_zipper_res4.ply", 26, 4, 70, 89, 1, -1},
    {"fandisk.off", 0, 0, 0, 0, 1, 0},
    {"armadillo.obj", 0, 0, 0, 0, 1, 0},
    {"fertility.off", 0, 0, 0, 0, 1, 4},
    {"rocker-arm.off", 0, 0, 0, 0, 1, 1},
    {"torus.off", 0, 0, 0, 0, 1, 1},
    {"camelhead.off", 56, 1, 0, 0, 1, -1},
    {"beetle.off", 1136, 11, 0, 0, 1, -1},
    {"horse.ply", 0, 0, 0, 0, 1, 0},
    {"footbones.ply", 0, 0, 0, 0, 26, 0},
    {"Wuson.wrl", 2338, 187, 0, 12, 179, -1},
    {"Spider_binary.stl", 72, 6, 16, 20, 18, -1},
};
// clang-format on

class RealTopology : public ::testing::TestWithParam<Expected>
{
};

}  // namespace

TEST_P(RealTopology, MatchesSources)
{
    MESHDIFF_REQUIRE_DATA(GetParam().file);
    static Registry reg;
    static bool loaded = (reg.load_directory(test::plugin_dir()), true);
    ASSERT_TRUE(loaded);
    const auto t = count_topology(load_mesh(reg, data_path_.string()));
    const Expected& e = GetParam();
    EXPECT_EQ(long(t.boundary_edges), e.boundary_edges);
    EXPECT_EQ(long(t.boundary_loops), e.boundary_loops);
    EXPECT_EQ(long(t.non_manifold_edges), e.nm_edges);
    EXPECT_EQ(long(t.non_manifold_vertices), e.nm_vertices);
    EXPECT_EQ(long(t.components), e.components);
    if (e.genus >= 0) {
        EXPECT_EQ(t.genus, e.genus);
        EXPECT_EQ(t.closed_components, t.components);
    }
}

INSTANTIATE_TEST_SUITE_P(Sources, RealTopology, ::testing::ValuesIn(sources),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                             return test::param_name(info.param.file);
                         });

TEST(Topology, SpiderDegenerateAndFlippedCounts)
{
    MESHDIFF_REQUIRE_DATA("Spider_binary.stl");
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const auto t = count_topology(load_mesh(reg, data_path_.string()));
    EXPECT_EQ(t.degenerate_faces, 56u);
    EXPECT_EQ(t.inconsistent_edges, 10u);
}

TEST(Topology, CowBurkardtHasTwelveFlippedEdges)
{
    MESHDIFF_REQUIRE_DATA("cow_burkardt.ply");
    Registry reg;
    reg.load_directory(test::plugin_dir());
    EXPECT_EQ(count_topology(load_mesh(reg, data_path_.string())).inconsistent_edges, 12u);
}

TEST(Topology, CountsDoNotDependOnTheThreadCount)
{
    // More vertices than one parallel chunk, with a pinch, a repeated corner, a three-face edge,
    // a hole and an unreferenced vertex.
    TriangleMesh m = test::pinched_spheres(2);
    const auto offset = static_cast<std::uint32_t>(shapes::icosphere(1, 4).positions.size());
    m.faces.push_back({m.faces[7][0], m.faces[7][0], m.faces[7][1]});
    m.faces.push_back({m.faces[11][0], m.faces[11][1], offset + 5});
    m.faces.erase(m.faces.begin() + 20);
    const auto serial = count_topology(m, 1);
    EXPECT_EQ(serial.unreferenced_vertices, 1u);
    EXPECT_EQ(serial.degenerate_faces, 1u);
    EXPECT_GE(serial.non_manifold_edges, 1u);
    EXPECT_GE(serial.non_manifold_vertices, 3u);
    // The hole, and the flap's two free edges (its third edge is the three-face one).
    EXPECT_EQ(serial.boundary_loops, 2u);
    EXPECT_EQ(serial.boundary_edges, 5u);
    EXPECT_EQ(serial.components, 1u);
    for (int threads : {0, 2, 4}) {
        const auto t = count_topology(m, threads);
        EXPECT_EQ(t.edges, serial.edges);
        EXPECT_EQ(t.components, serial.components);
        EXPECT_EQ(t.boundary_edges, serial.boundary_edges);
        EXPECT_EQ(t.boundary_loops, serial.boundary_loops);
        EXPECT_EQ(t.euler_characteristic, serial.euler_characteristic);
        EXPECT_EQ(t.genus, serial.genus);
        EXPECT_EQ(t.closed_components, serial.closed_components);
        EXPECT_EQ(t.non_manifold_edges, serial.non_manifold_edges);
        EXPECT_EQ(t.non_manifold_vertices, serial.non_manifold_vertices);
        EXPECT_EQ(t.degenerate_faces, serial.degenerate_faces);
        EXPECT_EQ(t.inconsistent_edges, serial.inconsistent_edges);
    }
}

// SPDX-License-Identifier: MIT
// simplifier.quadric: face targets on real meshes, closed topology kept, analytic cases (plane,
// cube, sphere), determinism (also across thread counts), untouched input, ratio / max-error
// targets, degenerate inputs, both schedules (passes, heap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"
#include "quadric.h"
#include "simplifier_checks.h"
#include "test_support.h"
#include "topology.h"

namespace {

using namespace meshdiff;
using test::expect_faces_near;
using test::expect_same_closed_topology;
using test::expect_same_result;
using test::expect_valid_result;

SimplifyTarget faces(double n)
{
    return {SimplifyTarget::Kind::FaceCount, n};
}

double mesh_area(const TriangleMesh& m)
{
    double a = 0;
    for (std::size_t f = 0; f < m.n_faces(); ++f) a += face_area(m, f);
    return a;
}

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b)
{
    return a.positions == b.positions && a.faces == b.faces;
}

class QuadricRealMesh : public ::testing::TestWithParam<std::pair<const char*, double>>
{
};

TEST_P(QuadricRealMesh, ReachesFaceTargetWithinHalfPercent)
{
    const auto [name, fraction] = GetParam();
    MESHDIFF_REQUIRE_DATA(name);
    const TriangleMesh in = test::load_data_mesh(name);
    const std::size_t target =
        fraction > 1 ? static_cast<std::size_t>(fraction)
                     : static_cast<std::size_t>(fraction * static_cast<double>(in.n_faces()));
    const SimplifyResult r = quadric::simplify(in, faces(static_cast<double>(target)), {});
    expect_valid_result(in, r);
    expect_faces_near(r, target);
    EXPECT_TRUE(r.warnings.empty() || r.mesh.n_faces() <= target);
}

INSTANTIATE_TEST_SUITE_P(Data, QuadricRealMesh,
                         ::testing::Values(std::pair{"cow.off", 1000.0},
                                           std::pair{"fandisk.off", 0.25},
                                           std::pair{"footbones.ply", 0.5},
                                           std::pair{"armadillo.obj", 5000.0}));

class QuadricClosedMesh : public ::testing::TestWithParam<const char*>
{
};

TEST_P(QuadricClosedMesh, KeepsClosedManifoldGenusAndNoFlippedFace)
{
    const char* name = GetParam();
    MESHDIFF_REQUIRE_DATA(name);
    const TriangleMesh in = test::load_data_mesh(name);
    const std::size_t target = in.n_faces() / 5;
    const SimplifyResult r = quadric::simplify(in, faces(static_cast<double>(target)), {});
    expect_valid_result(in, r);
    expect_faces_near(r, target);
    expect_same_closed_topology(in, r.mesh);
    EXPECT_LT(test::max_normal_deviation_deg(in, r.mesh), 90.0);
}

INSTANTIATE_TEST_SUITE_P(Data, QuadricClosedMesh,
                         ::testing::Values("fandisk.off", "rocker-arm.off", "fertility.off"));

TEST(Quadric, PlanarGridSimplifiesWithZeroErrorAndKeepsItsBoundary)
{
    const TriangleMesh in = shapes::plane_grid(16, 16);
    const SimplifyResult r = quadric::simplify(in, faces(20), {});
    expect_valid_result(in, r);
    EXPECT_LE(r.mesh.n_faces(), 20u);
    EXPECT_LE(r.reported_error, 1e-12);
    // planar: every vertex still at z = 0; boundary kept: the square's area and its 4 corners.
    for (const Vec3& p : r.mesh.positions) EXPECT_LE(std::abs(p.z), 1e-12);
    EXPECT_NEAR(mesh_area(r.mesh), 1.0, 1e-9);
    const topology::TopologyCounts t = topology::count_topology(r.mesh);
    EXPECT_EQ(t.boundary_loops, 1u);
    EXPECT_EQ(t.components, 1u);
    int corners = 0;
    for (const Vec3& p : r.mesh.positions) {
        const bool on_x = p.x == 0 || p.x == 1;
        const bool on_y = p.y == 0 || p.y == 1;
        if (on_x && on_y)
            ++corners;
    }
    EXPECT_EQ(corners, 4);
    // boundary vertices stay on the square's border
    for (const Vec3& p : r.mesh.positions) {
        EXPECT_GE(p.x, -1e-12);
        EXPECT_LE(p.x, 1 + 1e-12);
        EXPECT_GE(p.y, -1e-12);
        EXPECT_LE(p.y, 1 + 1e-12);
    }
}

TEST(Quadric, SubdividedCubeReducesToTwelveTrianglesWithExactCorners)
{
    const TriangleMesh in = shapes::cube(2.0, 6);
    const SimplifyResult r = quadric::simplify(in, faces(12), {});
    expect_valid_result(in, r);
    ASSERT_EQ(r.mesh.n_faces(), 12u);
    ASSERT_EQ(r.mesh.n_vertices(), 8u);
    std::set<std::array<double, 3>> corners;
    for (const Vec3& p : r.mesh.positions) corners.insert({p.x, p.y, p.z});
    for (double x : {-1.0, 1.0})
        for (double y : {-1.0, 1.0})
            for (double z : {-1.0, 1.0}) EXPECT_EQ(corners.count({x, y, z}), 1u);
    // the face planes come from rounded grid coordinates: their quadric error is rounding
    // (~1e-16 of the squared size), whose square root is the reported error
    EXPECT_LE(r.reported_error, 1e-6);
    EXPECT_NEAR(mesh_area(r.mesh), 24.0, 1e-9);
    expect_same_closed_topology(in, r.mesh);
}

TEST(Quadric, TetrahedronIsNotCollapsed)
{
    TriangleMesh tet;
    tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tet.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    const SimplifyResult r = quadric::simplify(tet, faces(1), {});
    EXPECT_EQ(r.mesh.n_faces(), 4u);
    EXPECT_FALSE(r.warnings.empty());
}

TEST(Quadric, SphereReportedErrorIsConsistentWithMeasuredHausdorff)
{
    const TriangleMesh in = shapes::icosphere(1.0, 5);
    const SimplifyResult r = quadric::simplify(in, faces(1000), {});
    expect_valid_result(in, r);
    expect_same_closed_topology(in, r.mesh);
    const double h = test::hausdorff_upper(in, r.mesh).symmetric();
    // the reported error is a weighted RMS plane distance of one placed vertex: below the
    // measured surface distance, and within an order of magnitude of it.
    EXPECT_GT(r.reported_error, 0.0);
    EXPECT_LE(r.reported_error, h);
    EXPECT_GE(r.reported_error, 0.1 * h);
    // the chord sagitta of 1000 faces on a unit sphere bounds how close any mesh can be
    EXPECT_LT(h, 0.02);
}

TEST(Quadric, DeterministicAndLeavesInputUntouched)
{
    const TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    const TriangleMesh copy = in;
    const SimplifyResult a = quadric::simplify(in, faces(300), {});
    const SimplifyResult b = quadric::simplify(in, faces(300), {});
    EXPECT_TRUE(same_mesh(in, copy));
    EXPECT_TRUE(same_mesh(a.mesh, b.mesh));
    EXPECT_EQ(a.vertex_origin, b.vertex_origin);
    EXPECT_EQ(a.reported_error, b.reported_error);
    expect_same_closed_topology(in, a.mesh);
}

TEST(Quadric, VertexOriginOfEndpointPlacementIsTheInputPosition)
{
    const TriangleMesh in = shapes::icosphere(1.0, 3);
    quadric::Settings s;
    s.placement = quadric::Placement::Endpoints;
    const SimplifyResult r = quadric::simplify(in, faces(200), s);
    expect_valid_result(in, r);
    for (std::size_t i = 0; i < r.mesh.n_vertices(); ++i) {
        EXPECT_EQ(r.mesh.positions[i], in.positions[r.vertex_origin[i]]);
    }
}

TEST(Quadric, RatioTarget)
{
    const TriangleMesh in = shapes::icosphere(1.0, 4);
    const SimplifyResult r = quadric::simplify(in, {SimplifyTarget::Kind::Ratio, 0.1}, {});
    expect_valid_result(in, r);
    expect_faces_near(r, 512);
}

TEST(Quadric, MaxErrorTargetStopsAtTheBound)
{
    const TriangleMesh in = shapes::icosphere(1.0, 4);
    const double bound = 1e-3;
    const SimplifyResult r = quadric::simplify(in, {SimplifyTarget::Kind::MaxError, bound}, {});
    expect_valid_result(in, r);
    EXPECT_LE(r.reported_error, bound);
    EXPECT_LT(r.mesh.n_faces(), in.n_faces());
    // a tighter bound keeps more faces
    const SimplifyResult tight =
        quadric::simplify(in, {SimplifyTarget::Kind::MaxError, bound / 10}, {});
    EXPECT_GT(tight.mesh.n_faces(), r.mesh.n_faces());
    EXPECT_LE(tight.reported_error, bound / 10);
}

TEST(Quadric, MemorylessPlacementKeepsTopology)
{
    const TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    quadric::Settings s;
    s.placement = quadric::Placement::Memoryless;
    const SimplifyResult r = quadric::simplify(in, faces(400), s);
    expect_valid_result(in, r);
    expect_faces_near(r, 400);
    expect_same_closed_topology(in, r.mesh);
    EXPECT_LT(test::max_normal_deviation_deg(in, r.mesh), 90.0);
}

TEST(Quadric, PreserveBoundaryKeepsEveryBoundaryVertex)
{
    const TriangleMesh in = shapes::plane_grid(12, 12);
    quadric::Settings s;
    s.preserve_boundary = true;
    const SimplifyResult r = quadric::simplify(in, faces(1), s);
    expect_valid_result(in, r);
    EXPECT_EQ(topology::count_topology(r.mesh).boundary_edges, 48u);
    EXPECT_NEAR(mesh_area(r.mesh), 1.0, 1e-9);
    EXPECT_FALSE(r.warnings.empty());
}

TEST(Quadric, NonManifoldInputsGiveAResult)
{
    for (const char* name : {"Spider_binary.stl", "bun_zipper_res4.ply"}) {
        const std::filesystem::path path = test::shared_data_dir() / name;
        if (!std::filesystem::exists(path))
            continue;
        const TriangleMesh in = test::load_data_mesh(name);
        const SimplifyResult r = quadric::simplify(in, {SimplifyTarget::Kind::Ratio, 0.3}, {});
        expect_valid_result(in, r);
        EXPECT_LT(r.mesh.n_faces(), in.n_faces()) << name;
        EXPECT_FALSE(r.warnings.empty()) << name;
    }
}

TEST(Quadric, PassesGiveTheSameResultAtAnyThreadCount)
{
    // 20480 faces: 5 blocks of the parallel edge evaluation
    const TriangleMesh in = shapes::icosphere(1.0, 5);
    quadric::Settings s;
    s.threads = 1;
    const SimplifyResult one = quadric::simplify(in, faces(1000), s);
    s.threads = 2;
    const SimplifyResult two = quadric::simplify(in, faces(1000), s);
    s.threads = 0;
    const SimplifyResult all = quadric::simplify(in, faces(1000), s);
    expect_same_result(one, two);
    expect_same_result(one, all);
    expect_valid_result(in, one);
    expect_faces_near(one, 1000);
    expect_same_closed_topology(in, one.mesh);
}

class QuadricSchedule : public ::testing::TestWithParam<quadric::Schedule>
{
protected:
    quadric::Settings settings() const
    {
        quadric::Settings s;
        s.schedule = GetParam();
        return s;
    }
};

TEST_P(QuadricSchedule, CubeToTwelveTrianglesWithExactCorners)
{
    const TriangleMesh in = shapes::cube(2.0, 6);
    const SimplifyResult r = quadric::simplify(in, faces(12), settings());
    expect_valid_result(in, r);
    ASSERT_EQ(r.mesh.n_faces(), 12u);
    for (const Vec3& p : r.mesh.positions) {
        EXPECT_EQ(std::abs(p.x), 1.0);
        EXPECT_EQ(std::abs(p.y), 1.0);
        EXPECT_EQ(std::abs(p.z), 1.0);
    }
    expect_same_closed_topology(in, r.mesh);
}

TEST_P(QuadricSchedule, PlanarGridKeepsZeroErrorAndItsArea)
{
    const TriangleMesh in = shapes::plane_grid(16, 16);
    const SimplifyResult r = quadric::simplify(in, faces(20), settings());
    expect_valid_result(in, r);
    EXPECT_LE(r.mesh.n_faces(), 20u);
    EXPECT_LE(r.reported_error, 1e-12);
    EXPECT_NEAR(mesh_area(r.mesh), 1.0, 1e-9);
}

TEST_P(QuadricSchedule, TorusKeepsTopologyInEveryPlacement)
{
    const TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    for (quadric::Placement p : {quadric::Placement::Optimal, quadric::Placement::Memoryless,
                                 quadric::Placement::Endpoints}) {
        quadric::Settings s = settings();
        s.placement = p;
        const SimplifyResult r = quadric::simplify(in, faces(300), s);
        expect_valid_result(in, r);
        expect_faces_near(r, 300);
        expect_same_closed_topology(in, r.mesh);
        EXPECT_LT(test::max_normal_deviation_deg(in, r.mesh), 90.0);
        expect_same_result(r, quadric::simplify(in, faces(300), s));
    }
}

TEST_P(QuadricSchedule, MaxErrorIsNeverExceeded)
{
    const TriangleMesh in = shapes::icosphere(1.0, 4);
    for (quadric::Placement p : {quadric::Placement::Optimal, quadric::Placement::Memoryless}) {
        quadric::Settings s = settings();
        s.placement = p;
        const SimplifyResult r = quadric::simplify(in, {SimplifyTarget::Kind::MaxError, 2e-3}, s);
        expect_valid_result(in, r);
        EXPECT_LE(r.reported_error, 2e-3);
        EXPECT_LT(r.mesh.n_faces(), in.n_faces() / 2);
    }
}

TEST_P(QuadricSchedule, PreserveBoundaryAndTetrahedron)
{
    quadric::Settings s = settings();
    s.preserve_boundary = true;
    const TriangleMesh grid = shapes::plane_grid(12, 12);
    const SimplifyResult r = quadric::simplify(grid, faces(1), s);
    EXPECT_EQ(topology::count_topology(r.mesh).boundary_edges, 48u);
    TriangleMesh tet;
    tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tet.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    EXPECT_EQ(quadric::simplify(tet, faces(1), settings()).mesh.n_faces(), 4u);
}

// Faces of mixed orientation: the two faces of such an edge run it in the same direction (the
// passes take an edge from its half-edge a -> b with a < b, so these are taken from both
// sides). Quadrics, checks and placement do not depend on orientation, so flipping faces must
// not change which vertices survive where.
TEST_P(QuadricSchedule, FlippedFacesGiveTheSameVerticesOrAsGoodAResult)
{
    // a torus with its vertices jittered, so no two edges cost the same
    TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    for (std::size_t v = 0; v < in.n_vertices(); ++v) {
        const double t = static_cast<double>(v);
        in.positions[v] +=
            2e-3 * Vec3{std::sin(7.1 * t), std::sin(3.3 * t + 1), std::sin(5.7 * t + 2)};
    }
    TriangleMesh flipped = in;
    for (std::size_t f = 0; f < flipped.n_faces(); f += 3)
        std::swap(flipped.faces[f][1], flipped.faces[f][2]);
    const SimplifyResult a = quadric::simplify(in, faces(300), settings());
    const SimplifyResult b = quadric::simplify(flipped, faces(300), settings());
    expect_valid_result(flipped, b);
    EXPECT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
    if (GetParam() == quadric::Schedule::Heap) {
        // a strict order by cost: where each edge is collected from cannot matter
        EXPECT_EQ(a.mesh.positions, b.mesh.positions);
        EXPECT_EQ(a.vertex_origin, b.vertex_origin);
        return;
    }
    // the passes try collapses of one cost bin (1/8 apart) in collection order, and a flipped
    // face changes from which face an edge is collected: another result, as close to the input
    const double ha = test::hausdorff_upper(in, a.mesh).symmetric();
    const double hb = test::hausdorff_upper(in, b.mesh).symmetric();
    EXPECT_LT(hb, 1.25 * ha);
    EXPECT_GT(hb, 0.8 * ha);
}

INSTANTIATE_TEST_SUITE_P(Both, QuadricSchedule,
                         ::testing::Values(quadric::Schedule::Passes, quadric::Schedule::Heap),
                         [](const auto& info) {
                             return std::string(info.param == quadric::Schedule::Passes ? "Passes"
                                                                                        : "Heap");
                         });

TEST(Quadric, HeapScheduleOnARealMesh)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh in = test::load_data_mesh("fandisk.off");
    quadric::Settings s;
    s.schedule = quadric::Schedule::Heap;
    const std::size_t target = in.n_faces() / 5;
    const SimplifyResult r = quadric::simplify(in, faces(static_cast<double>(target)), s);
    expect_valid_result(in, r);
    expect_faces_near(r, target);
    expect_same_closed_topology(in, r.mesh);
    EXPECT_LT(test::max_normal_deviation_deg(in, r.mesh), 90.0);
}

TEST(Quadric, BadInputThrows)
{
    TriangleMesh empty;
    EXPECT_THROW(quadric::simplify(empty, faces(1), {}), InvalidInputError);
    TriangleMesh bad = shapes::cube(1.0, 1);
    bad.faces[0][0] = 99;
    EXPECT_THROW(quadric::simplify(bad, faces(1), {}), InvalidInputError);
    quadric::Settings s;
    s.max_normal_change_deg = 0;
    EXPECT_THROW(quadric::simplify(shapes::cube(1.0, 2), faces(12), s), ParamError);
}

}  // namespace

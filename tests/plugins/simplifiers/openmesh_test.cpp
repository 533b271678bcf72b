// SPDX-License-Identifier: MIT
#include "openmesh_decimater.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "simplifier_checks.h"
#include "test_support.h"

using namespace meshdiff;
namespace om = meshdiff::openmesh_decimater;

namespace {

SimplifyTarget faces(double n)
{
    return {SimplifyTarget::Kind::FaceCount, n};
}

bool has_warning(const SimplifyResult& r, const std::string& text)
{
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// Halfedge collapses never move a vertex: each output vertex is exactly its origin.
void expect_positions_are_origins(const TriangleMesh& input, const SimplifyResult& r)
{
    ASSERT_EQ(r.vertex_origin.size(), r.mesh.n_vertices());
    for (std::size_t i = 0; i < r.mesh.n_vertices(); ++i) {
        const Vec3& a = r.mesh.positions[i];
        const Vec3& b = input.positions[r.vertex_origin[i]];
        ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << "output vertex " << i;
    }
}

struct FaceCase
{
    const char* file;
    double ratio;
};

class RealMesh : public ::testing::TestWithParam<FaceCase>
{
};

}  // namespace

// Face targets at 10% of the input (armadillo: 50%, to keep the test fast: OpenMesh takes about
// 3 s of CPU for 86k -> 8.6k faces): the Decimater counts faces per collapse and stops at the
// target. cow.off's pinch vertex is a complex vertex for OpenMesh: its faces beyond the first
// fan are skipped with a warning.
TEST_P(RealMesh, FaceTargetReached)
{
    MESHDIFF_REQUIRE_DATA(GetParam().file);
    const TriangleMesh input = test::load_data_mesh(GetParam().file);
    const TriangleMesh copy = input;
    const auto target = static_cast<std::size_t>(GetParam().ratio * double(input.n_faces()));
    const SimplifyResult r = om::simplify(input, faces(double(target)), {}, Progress::none());
    test::expect_valid_result(input, r);
    expect_positions_are_origins(input, r);
    test::expect_faces_near(r, target);
    EXPECT_EQ(input.positions, copy.positions);
    EXPECT_EQ(input.faces, copy.faces);
    EXPECT_EQ(test::scalar_of(r, "skipped_faces") > 0, has_warning(r, "input faces skipped"));
    std::cout << GetParam().file << ": target " << target << " reached " << r.mesh.n_faces()
              << ", skipped " << test::scalar_of(r, "skipped_faces") << "\n";
}

INSTANTIATE_TEST_SUITE_P(OpenMesh, RealMesh,
                         ::testing::Values(FaceCase{"cow.off", 0.1}, FaceCase{"fandisk.off", 0.1},
                                           FaceCase{"footbones.ply", 0.1},
                                           FaceCase{"armadillo.obj", 0.5}),
                         [](const auto& info) { return test::param_name(info.param.file); });

// fandisk is closed, manifold, genus 0: OpenMesh's collapse checks (link condition) keep that,
// and ModNormalFlipping forbids flipped faces.
// The reported error is an area-weighted RMS distance to the planes of the merged faces; the
// measured one-sided Hausdorff distance is larger (RMS is below the max, and the planes extend
// beyond their faces): on fandisk at 10% it is 0.56 of it. The test pins the order of magnitude.
TEST(OpenMesh, FandiskClosedManifoldUnflippedAndErrorAgainstHausdorff)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh input = test::load_data_mesh("fandisk.off");
    const SimplifyResult r = om::simplify(input, faces(1445), {}, Progress::none());
    test::expect_valid_result(input, r);
    test::expect_same_closed_topology(input, r.mesh);
    EXPECT_LT(test::max_normal_deviation_deg(input, r.mesh), 90.0);
    EXPECT_TRUE(r.warnings.empty());
    const test::HausdorffUpper h = test::hausdorff_upper(input, r.mesh);
    std::cout << "fandisk 10%: reported " << r.reported_error << ", hausdorff in->out " << h.a_to_b
              << ", out->in " << h.b_to_a << ", max quadric "
              << test::scalar_of(r, "max_quadric_error") << "\n";
    EXPECT_GT(r.reported_error, 0);
    EXPECT_LE(r.reported_error, h.symmetric());
    EXPECT_GE(r.reported_error, 0.05 * h.symmetric());
}

// A MaxError target bounds the RMS plane distance as rated when a collapse is queued; the
// reported value (rated when done) can exceed it, and then a warning says so. A larger bound
// removes more faces.
TEST(OpenMesh, MaxErrorBoundsReportedErrorOrWarns)
{
    MESHDIFF_REQUIRE_DATA("footbones.ply");
    const TriangleMesh input = test::load_data_mesh("footbones.ply");
    const double diag = bounding_box(input).diagonal();
    std::size_t previous = input.n_faces() + 1;
    for (double rel : {0.0005, 0.004}) {
        const double e = rel * diag;
        const SimplifyResult r =
            om::simplify(input, {SimplifyTarget::Kind::MaxError, e}, {}, Progress::none());
        test::expect_valid_result(input, r);
        std::cout << "max error " << e << ": reported " << r.reported_error << ", faces "
                  << r.mesh.n_faces() << "\n";
        EXPECT_EQ(r.reported_error > e, has_warning(r, "exceeded"));
        EXPECT_LE(r.reported_error, 1.5 * e);
        EXPECT_LT(r.mesh.n_faces(), previous);
        previous = r.mesh.n_faces();
    }
}

// The reported error does not depend on the mesh's units: scaling the input by s scales it by s
// and leaves the connectivity as it is (the Decimater runs on the input scaled to unit diagonal).
TEST(OpenMesh, ScaleInvariant)
{
    TriangleMesh a = shapes::torus(2.0, 0.6, 40, 20);
    TriangleMesh b = a;
    for (Vec3& p : b.positions) p = p * 1000.0;
    const SimplifyResult ra = om::simplify(a, faces(300), {}, Progress::none());
    const SimplifyResult rb = om::simplify(b, faces(300), {}, Progress::none());
    EXPECT_EQ(ra.mesh.faces, rb.mesh.faces);
    EXPECT_EQ(ra.vertex_origin, rb.vertex_origin);
    EXPECT_NEAR(rb.reported_error, 1000.0 * ra.reported_error, 1e-6 * rb.reported_error);
}

// A flat grid: every quadric is zero on the plane, so the target is reached with error 0.
TEST(OpenMesh, FlatGridHasZeroError)
{
    const TriangleMesh grid = shapes::plane_grid(20, 20, 1.0);
    const SimplifyResult r = om::simplify(grid, faces(100), {}, Progress::none());
    test::expect_valid_result(grid, r);
    test::expect_faces_near(r, 100, 0.02);
    EXPECT_LT(r.reported_error, 1e-9);
}

// The optional modules constrain the result: ModEdgeLength with a limit below every edge allows
// no collapse, so the target is not reached and a warning says what was.
TEST(OpenMesh, ModulesConstrain)
{
    const TriangleMesh sphere = shapes::icosphere(1.0, 3);
    om::Settings s;
    s.edge_length = true;
    s.max_edge_length = 1e-3;
    const SimplifyResult r = om::simplify(sphere, faces(100), s, Progress::none());
    EXPECT_EQ(r.mesh.n_faces(), sphere.n_faces());
    EXPECT_TRUE(has_warning(r, "not reached: " + std::to_string(sphere.n_faces()) + " faces"));
    om::Settings h;
    h.hausdorff = true;
    h.hausdorff_tolerance = 0.01;
    h.aspect_ratio = true;
    const SimplifyResult rh = om::simplify(sphere, faces(100), h, Progress::none());
    test::expect_valid_result(sphere, rh);
    EXPECT_GT(rh.mesh.n_faces(), 100u);
    EXPECT_LT(rh.mesh.n_faces(), sphere.n_faces());
    // ModHausdorff checks the input vertices: every input vertex stays within the tolerance
    // (OpenMesh assigns each to a face; the whole surface may be slightly farther).
    const test::HausdorffUpper d = test::hausdorff_upper(sphere, rh.mesh);
    std::cout << "hausdorff module 0.01: measured in->out " << d.a_to_b << "\n";
    EXPECT_LE(d.a_to_b, 0.02);
}

TEST(OpenMesh, Deterministic)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh input = test::load_data_mesh("cow.off");
    const SimplifyResult a = om::simplify(input, faces(1000), {}, Progress::none());
    const SimplifyResult b = om::simplify(input, faces(1000), {}, Progress::none());
    test::expect_same_result(a, b);
}

class Degenerate : public ::testing::TestWithParam<const char*>
{
};

// Non-manifold levels of the bunny and the spider: OpenMesh refuses the complex faces; they are
// skipped with a warning that counts them, the rest is simplified.
TEST_P(Degenerate, SkipsRefusedFacesWithAWarning)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    const TriangleMesh input = test::load_data_mesh(GetParam());
    const SimplifyResult r =
        om::simplify(input, {SimplifyTarget::Kind::Ratio, 0.3}, {}, Progress::none());
    test::expect_valid_result(input, r);
    expect_positions_are_origins(input, r);
    const double skipped = test::scalar_of(r, "skipped_faces");
    std::cout << GetParam() << ": skipped " << skipped << ", reached " << r.mesh.n_faces() << "\n";
    EXPECT_GT(skipped, 0);
    EXPECT_TRUE(has_warning(r, std::to_string(static_cast<long>(skipped)) + " of " +
                                   std::to_string(input.n_faces()) + " input faces skipped"));
}

INSTANTIATE_TEST_SUITE_P(OpenMesh, Degenerate,
                         ::testing::Values("Spider_binary.stl", "bun_zipper_res2.ply",
                                           "bun_zipper_res3.ply", "bun_zipper_res4.ply"),
                         [](const auto& info) { return test::param_name(info.param); });

TEST(OpenMesh, NoAcceptedFaceIsAClearError)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.faces = {{0, 0, 1}, {1, 2, 2}};
    const std::string msg = test::error_message<InvalidInputError>(
        [&] { om::simplify(m, faces(1), {}, Progress::none()); });
    EXPECT_NE(msg.find("accepted none of the 2 faces"), std::string::npos) << msg;
}

TEST(OpenMesh, Cancels)
{
    const TriangleMesh sphere = shapes::icosphere(1.0, 5);
    Progress progress([](double, std::string_view) { return false; });
    EXPECT_THROW(om::simplify(sphere, faces(100), {}, progress), Cancelled);
}

TEST(OpenMesh, PluginLoadsAndRuns)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, "openmesh");
    EXPECT_EQ(info.id, "simplifier.openmesh");
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh sphere = shapes::icosphere(1.0, 3);
    const SimplifyResult r = registry.simplifier(info).simplify(
        sphere, {SimplifyTarget::Kind::Ratio, 0.25}, params, Progress::none());
    test::expect_valid_result(sphere, r);
    test::expect_faces_near(r, sphere.n_faces() / 4);
}

// SPDX-License-Identifier: MIT
#include "meshopt_simplifier.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "simplifier_checks.h"
#include "test_support.h"

using namespace meshdiff;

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

// Both meshoptimizer methods only select input vertices: each output vertex is its origin.
void expect_positions_are_origins(const TriangleMesh& input, const SimplifyResult& r)
{
    ASSERT_EQ(r.vertex_origin.size(), r.mesh.n_vertices());
    for (std::size_t i = 0; i < r.mesh.n_vertices(); ++i) {
        const Vec3& a = r.mesh.positions[i];
        const Vec3& b = input.positions[r.vertex_origin[i]];
        ASSERT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << "output vertex " << i;
    }
}

class RealMesh : public ::testing::TestWithParam<const char*>
{
};

}  // namespace

// Face targets at 10% of the input. simplify either gets within 0.5% or warns with what it
// reached. sloppy clustering never exceeds the target but picks the finest grid under it, which
// lands up to a grid step below (3-11% on these meshes): then it warns with the count reached.
TEST_P(RealMesh, FaceTargetReachedOrWarned)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    const TriangleMesh input = test::load_data_mesh(GetParam());
    const TriangleMesh copy = input;
    const std::size_t target = input.n_faces() / 10;
    for (meshopt::Mode mode : {meshopt::Mode::Simplify, meshopt::Mode::Sloppy}) {
        meshopt::Settings s;
        s.mode = mode;
        const SimplifyResult r =
            meshopt::simplify(input, faces(double(target)), s, Progress::none());
        test::expect_valid_result(input, r);
        expect_positions_are_origins(input, r);
        const std::size_t reached = r.mesh.n_faces();
        const bool near = reached + target / 200 >= target && reached <= target + target / 200;
        std::cout << GetParam() << (mode == meshopt::Mode::Sloppy ? " sloppy" : " simplify")
                  << ": target " << target << " reached " << reached << "\n";
        if (near) {
            test::expect_faces_near(r, target);
            EXPECT_TRUE(r.warnings.empty());
        } else if (mode == meshopt::Mode::Simplify) {
            EXPECT_GT(reached, target);
            EXPECT_TRUE(has_warning(r, "not reached")) << reached << " faces without a warning";
        } else {
            EXPECT_LT(reached, target);
            EXPECT_GE(reached, target * 85 / 100);
            EXPECT_TRUE(has_warning(r, "nearest clustering grid gives " + std::to_string(reached)));
        }
    }
    EXPECT_EQ(input.positions, copy.positions);
    EXPECT_EQ(input.faces, copy.faces);
}

INSTANTIATE_TEST_SUITE_P(Meshoptimizer, RealMesh,
                         ::testing::Values("cow.off", "fandisk.off", "footbones.ply",
                                           "armadillo.obj"),
                         [](const auto& info) { return test::param_name(info.param); });

// The reported error is meshoptimizer's (relative error × meshopt_simplifyScale); measured
// against the one-sided Hausdorff distance input -> output it is an underestimate of the same
// order: the collapse quadrics measure distance to planes, not to the output surface.
TEST(Meshoptimizer, ReportedErrorAgainstMeasuredHausdorff)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh input = test::load_data_mesh("fandisk.off");
    const SimplifyResult r = meshopt::simplify(input, faces(1445), {}, Progress::none());
    const test::HausdorffUpper h = test::hausdorff_upper(input, r.mesh);
    std::cout << "fandisk 10%: reported " << r.reported_error << ", hausdorff in->out " << h.a_to_b
              << ", out->in " << h.b_to_a << "\n";
    EXPECT_GT(r.reported_error, 0);
    EXPECT_LE(r.reported_error, h.symmetric());
    EXPECT_GE(r.reported_error, 0.05 * h.symmetric());
}

TEST(Meshoptimizer, MaxErrorTargetIsKeptOrWarned)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh input = test::load_data_mesh("cow.off");
    const double e = 0.005 * bounding_box(input).diagonal();
    for (meshopt::Mode mode : {meshopt::Mode::Simplify, meshopt::Mode::Sloppy}) {
        meshopt::Settings s;
        s.mode = mode;
        const SimplifyResult r =
            meshopt::simplify(input, {SimplifyTarget::Kind::MaxError, e}, s, Progress::none());
        test::expect_valid_result(input, r);
        std::cout << (mode == meshopt::Mode::Sloppy ? "sloppy" : "simplify") << " max error " << e
                  << ": reported " << r.reported_error << ", " << r.mesh.n_faces() << " faces\n";
        EXPECT_LT(r.mesh.n_faces(), input.n_faces());
        EXPECT_EQ(r.reported_error > e, has_warning(r, "exceeded"));
        if (mode == meshopt::Mode::Simplify) {
            EXPECT_LE(r.reported_error, e);
        }
        // Relative error times scale is the reported error.
        double relative = -1, scale = -1;
        for (const auto& [k, v] : r.scalars) {
            if (k == "relative_error")
                relative = v;
            if (k == "scale")
                scale = v;
        }
        EXPECT_NEAR(r.reported_error, relative * scale, 1e-12 * scale);
    }
}

// A flat grid has zero quadric error anywhere: it reaches its target with error ~0, and a
// locked border keeps every boundary vertex.
TEST(Meshoptimizer, FlatGridWithLockedBorder)
{
    const TriangleMesh grid = shapes::plane_grid(20, 20, 1.0);
    meshopt::Settings s;
    s.lock_border = true;
    const SimplifyResult r = meshopt::simplify(grid, faces(200), s, Progress::none());
    test::expect_valid_result(grid, r);
    EXPECT_LE(r.mesh.n_faces(), 200u);
    EXPECT_LT(r.reported_error, 1e-6);
    std::set<std::uint32_t> kept(r.vertex_origin.begin(), r.vertex_origin.end());
    for (std::uint32_t v = 0; v < grid.n_vertices(); ++v) {
        const Vec3& p = grid.positions[v];
        const bool border = p.x == 0.0 || p.x == 1.0 || p.y == 0.0 || p.y == 1.0;
        if (border) {
            EXPECT_TRUE(kept.count(v)) << "border vertex " << v << " removed";
        }
    }
}

TEST(Meshoptimizer, Deterministic)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh input = test::load_data_mesh("cow.off");
    for (meshopt::Mode mode : {meshopt::Mode::Simplify, meshopt::Mode::Sloppy}) {
        meshopt::Settings s;
        s.mode = mode;
        const SimplifyResult a = meshopt::simplify(input, faces(1000), s, Progress::none());
        const SimplifyResult b = meshopt::simplify(input, faces(1000), s, Progress::none());
        test::expect_same_result(a, b);
    }
}

class Degenerate : public ::testing::TestWithParam<const char*>
{
};

// Non-manifold, duplicated and degenerate faces give a valid result (meshoptimizer works on the
// index buffer and never fails); never a crash.
TEST_P(Degenerate, GivesAResult)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    const TriangleMesh input = test::load_data_mesh(GetParam());
    for (meshopt::Mode mode : {meshopt::Mode::Simplify, meshopt::Mode::Sloppy}) {
        meshopt::Settings s;
        s.mode = mode;
        const SimplifyResult r =
            meshopt::simplify(input, {SimplifyTarget::Kind::Ratio, 0.3}, s, Progress::none());
        test::expect_valid_result(input, r);
        expect_positions_are_origins(input, r);
    }
}

INSTANTIATE_TEST_SUITE_P(Meshoptimizer, Degenerate,
                         ::testing::Values("Spider_binary.stl", "bun_zipper_res2.ply",
                                           "bun_zipper_res3.ply", "bun_zipper_res4.ply"),
                         [](const auto& info) { return test::param_name(info.param); });

TEST(Meshoptimizer, EmptyInputIsAnError)
{
    TriangleMesh empty;
    empty.positions = {{0, 0, 0}};
    EXPECT_THROW(meshopt::simplify(empty, faces(1), {}, Progress::none()), InvalidInputError);
}

TEST(Meshoptimizer, PluginLoadsAndRuns)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, "meshoptimizer");
    EXPECT_EQ(info.id, "simplifier.meshoptimizer");
    ParamSet params = Registry::params_for(info, {});
    params.set("mode", std::string("sloppy"));
    const TriangleMesh sphere = shapes::icosphere(1.0, 3);
    const SimplifyResult r = registry.simplifier(info).simplify(
        sphere, {SimplifyTarget::Kind::Ratio, 0.25}, params, Progress::none());
    test::expect_valid_result(sphere, r);
    EXPECT_LT(r.mesh.n_faces(), sphere.n_faces());
}

// SPDX-License-Identifier: MIT
// simplifier.envelope: the promise (both one-sided Hausdorff distances <= ε, measured by
// metric.hausdorff's bounded algorithm) on real and analytic meshes, topology, face targets,
// determinism, non-manifold inputs, and the plugin adapter.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "envelope.h"
#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "meshdiff/closest_point.h"
#include "point_triangle.h"
#include "simplifier_checks.h"
#include "test_support.h"

namespace meshdiff {
namespace {

using test::expect_faces_near;
using test::expect_same_closed_topology;
using test::expect_valid_result;
using test::hausdorff_upper;
using test::load_data_mesh;
using test::max_normal_deviation_deg;

//! An open square with a smooth bump: the boundary must be kept within ε too.
TriangleMesh plane_with_bump()
{
    TriangleMesh m = shapes::plane_grid(40, 40, 1.0);
    for (Vec3& p : m.positions) {
        const double r2 = (p.x - 0.5) * (p.x - 0.5) + (p.y - 0.5) * (p.y - 0.5);
        p.z = 0.2 * std::exp(-r2 / 0.02);
    }
    return m;
}

SimplifyResult run(const TriangleMesh& in, double relative_eps, std::size_t target = 0)
{
    envelope::Settings s;
    s.epsilon = relative_eps * bounding_box(in).diagonal();
    s.target_faces = target;
    return envelope::simplify(in, s);
}

//! The method's promise: h(out, in) <= ε and h(in, out) <= ε, measured independently.
void expect_within_bound(const TriangleMesh& in, const SimplifyResult& r, double eps)
{
    const double tol = 1e-6 * bounding_box(in).diagonal();
    const test::HausdorffUpper h = hausdorff_upper(in, r.mesh, 1e-6);
    EXPECT_LE(h.a_to_b, eps + tol) << "input -> output";
    EXPECT_LE(h.b_to_a, eps + tol) << "output -> input";
    EXPECT_DOUBLE_EQ(r.reported_error, eps);
}

TEST(EnvelopeTest, PointTriangleDistanceMatchesTheCoreClosestPoint)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 20000; ++i) {
        const Vec3 a{u(rng), u(rng), u(rng)}, p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
        Vec3 b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
        if (i % 10 == 0)
            c = a + (b - a) * 0.3;  // collinear: zero area
        if (i % 17 == 0)
            b = a;  // two corners equal
        // The core's closest point handles zero-area and thin triangles itself.
        const double want = closest_point_on_triangle(p, a, b, c).distance;
        ASSERT_NEAR(std::sqrt(bounded::point_triangle_sq(p, a, b, c)), want, 1e-12) << i;
    }
}

struct Case
{
    std::string name;
    double relative_eps;
};

void PrintTo(const Case& c, std::ostream* os)
{
    *os << c.name << " at " << c.relative_eps;
}

class EnvelopeBound : public ::testing::TestWithParam<Case>
{
};

TriangleMesh case_mesh(const std::string& name)
{
    if (name == "sphere")
        return shapes::icosphere(1.0, 4);
    if (name == "torus")
        return shapes::torus(1.0, 0.3, 48, 24);
    if (name == "bump")
        return plane_with_bump();
    return load_data_mesh(name);
}

TEST_P(EnvelopeBound, BothOneSidedDistancesStayWithinEpsilon)
{
    const Case& c = GetParam();
    if (c.name.find('.') != std::string::npos) {
        MESHDIFF_REQUIRE_DATA(c.name);
    }
    const TriangleMesh in = case_mesh(c.name);
    const SimplifyResult r = run(in, c.relative_eps);
    expect_valid_result(in, r);
    const double eps = c.relative_eps * bounding_box(in).diagonal();
    expect_within_bound(in, r, eps);
    // Not vacuous: the bound lets it remove most faces of these smooth or fine meshes.
    EXPECT_LT(r.mesh.n_faces(), in.n_faces() * 6 / 10)
        << r.mesh.n_faces() << " of " << in.n_faces();
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, EnvelopeBound,
    ::testing::Values(Case{"cow.off", 0.002}, Case{"cow.off", 0.01}, Case{"fandisk.off", 0.005},
                      Case{"footbones.ply", 0.005}, Case{"footbones.ply", 0.02},
                      Case{"bun_zipper_res3.ply", 0.003}, Case{"sphere", 0.002},
                      Case{"sphere", 0.02}, Case{"torus", 0.005}, Case{"bump", 0.001},
                      Case{"bump", 0.01}),
    [](const auto& info) {
        return test::param_name(info.param.name + "_" + std::to_string(info.param.relative_eps));
    });

TEST(EnvelopeTest, ClosedManifoldsKeepTopologyAndNoFaceFlips)
{
    for (const char* name : {"fandisk.off", "rocker-arm.off", "fertility.off"}) {
        MESHDIFF_REQUIRE_DATA(name);
        const TriangleMesh in = load_data_mesh(name);
        const SimplifyResult r = run(in, 0.01, in.n_faces() / 4);
        expect_valid_result(in, r);
        expect_same_closed_topology(in, r.mesh);
        EXPECT_LT(max_normal_deviation_deg(in, r.mesh), 90.0) << name;
        EXPECT_LT(r.mesh.n_faces(), in.n_faces() / 2) << name;
    }
}

TEST(EnvelopeTest, ReachesFaceTargetsWhenTheBoundAllows)
{
    struct Target
    {
        const char* name;
        std::size_t faces;
    };
    for (const Target t : {Target{"cow.off", 1000}, Target{"fandisk.off", 1500},
                           Target{"footbones.ply", 1500}, Target{"armadillo.obj", 43000}}) {
        MESHDIFF_REQUIRE_DATA(t.name);
        const TriangleMesh in = load_data_mesh(t.name);
        const SimplifyResult r = run(in, 0.05, t.faces);
        expect_valid_result(in, r);
        expect_faces_near(r, t.faces);
        EXPECT_TRUE(r.warnings.empty()) << t.name << ": " << r.warnings.front();
    }
}

TEST(EnvelopeTest, WarnsWhenTheBoundStopsItBeforeTheTarget)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh in = load_data_mesh("cow.off");
    const double rel = 0.0005;
    const SimplifyResult r = run(in, rel, 100);
    expect_valid_result(in, r);
    EXPECT_GT(r.mesh.n_faces(), 100u);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find(
                  "target 100 faces not reached: " + std::to_string(r.mesh.n_faces()) + " faces"),
              std::string::npos)
        << r.warnings[0];
    expect_within_bound(in, r, rel * bounding_box(in).diagonal());
}

TEST(EnvelopeTest, SameInputSameOutputAndTheInputIsUntouched)
{
    MESHDIFF_REQUIRE_DATA("footbones.ply");
    const TriangleMesh in = load_data_mesh("footbones.ply");
    const TriangleMesh copy = in;
    const SimplifyResult a = run(in, 0.01, 1000);
    const SimplifyResult b = run(in, 0.01, 1000);
    test::expect_same_result(a, b);
    EXPECT_EQ(in.positions, copy.positions);
    EXPECT_EQ(in.faces, copy.faces);
    // Output vertices are input vertices, unmoved.
    for (std::size_t v = 0; v < a.mesh.n_vertices(); ++v)
        ASSERT_EQ(a.mesh.positions[v], in.positions[a.vertex_origin[v]]);
}

TEST(EnvelopeTest, BatchesGiveTheSameResultAtAnyThreadCountAndRecheckWhatTheyShare)
{
    // The batch's checks run at once; those that read what an earlier commit of the batch
    // wrote are made again. The result must not depend on the threads, and the bound must hold
    // with the re-checks in play (a collapse proven on a stale state would break it).
    // (A tight bound re-makes many covers, some of them shared by two checks of a batch.)
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh in = load_data_mesh("fandisk.off");
    envelope::Settings s;
    s.epsilon = 0.005 * bounding_box(in).diagonal();
    s.threads = 1;
    const SimplifyResult one = envelope::simplify(in, s);
    s.threads = 2;
    const SimplifyResult two = envelope::simplify(in, s);
    test::expect_same_result(one, two);
    EXPECT_GT(test::scalar_of(two, "rechecked"), 0.0);
    EXPECT_GT(test::scalar_of(two, "batches"), 0.0);
    EXPECT_LT(test::scalar_of(two, "batches"), test::scalar_of(two, "collapses"));
    expect_within_bound(in, two, s.epsilon);
}

TEST(EnvelopeTest, NonManifoldInputsGiveABoundedResult)
{
    for (const char* name : {"Spider_binary.stl", "bun_zipper_res4.ply"}) {
        MESHDIFF_REQUIRE_DATA(name);
        const TriangleMesh in = load_data_mesh(name);
        const SimplifyResult r = run(in, 0.01, in.n_faces() / 4);
        expect_valid_result(in, r);
        expect_within_bound(in, r, 0.01 * bounding_box(in).diagonal());
        EXPECT_LT(r.mesh.n_faces(), in.n_faces()) << name;
    }
}

TEST(EnvelopeTest, RejectsANonPositiveBound)
{
    const TriangleMesh in = shapes::icosphere(1.0, 1);
    envelope::Settings s;
    s.epsilon = 0;
    EXPECT_NE(test::error_message<InvalidInputError>([&] {
                  envelope::simplify(in, s);
              }).find("epsilon must be positive"),
              std::string::npos);
}

TEST(EnvelopeTest, PluginTakesRatioAndMaxErrorTargets)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, "envelope");
    const Simplifier& simplifier = registry.simplifier(info);
    const TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    const double diag = bounding_box(in).diagonal();
    ParamSet params = Registry::params_for(info, {});
    const SimplifyResult ratio =
        simplifier.simplify(in, {SimplifyTarget::Kind::Ratio, 0.25}, params, Progress::none());
    expect_faces_near(ratio, in.n_faces() / 4);
    EXPECT_DOUBLE_EQ(ratio.reported_error, 0.005 * diag);  // the default epsilon
    const SimplifyResult bound =
        simplifier.simplify(in, {SimplifyTarget::Kind::MaxError, 0.03}, params, Progress::none());
    EXPECT_DOUBLE_EQ(bound.reported_error, 0.03);
    expect_within_bound(in, bound, 0.03);
    EXPECT_LT(bound.mesh.n_faces(), in.n_faces() / 2);
}

}  // namespace
}  // namespace meshdiff

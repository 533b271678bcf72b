// SPDX-License-Identifier: MIT
// simplifier.jade: the tracked error is what it claims (the distance of every input vertex to
// the output, checked by brute force), topology on closed manifolds, face targets, max-error
// targets, determinism, non-manifold inputs, and the plugin adapter.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "jade.h"
#include "vertex_queue.h"
#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "meshdiff/triangle_bvh.h"
#include "simplifier_checks.h"
#include "test_support.h"

namespace meshdiff {
namespace {

using test::expect_faces_near;
using test::expect_same_closed_topology;
using test::expect_valid_result;
using test::load_data_mesh;
using test::max_normal_deviation_deg;

SimplifyResult run_faces(const TriangleMesh& in, std::size_t target, bool eager = false)
{
    jade::Settings s;
    s.target_faces = target;
    s.eager_updates = eager;
    return jade::simplify(in, s);
}

//! max over referenced input vertices of the exact distance to the output surface.
double vertex_distance(const TriangleMesh& in, const TriangleMesh& out)
{
    const TriangleBvh index(out);
    std::vector<char> used(in.n_vertices(), 0);
    for (const Face& f : in.faces)
        for (std::uint32_t v : f) used[v] = 1;
    double worst = 0;
    for (std::size_t v = 0; v < in.n_vertices(); ++v)
        if (used[v])
            worst = std::max(worst, index.closest(in.positions[v]).distance);
    return worst;
}

// The queue jade and envelope share: least key first, ties by vertex index, one live entry
// per vertex, and the two update rules.
TEST(VertexQueue, LeastKeyFirstOneEntryPerVertexAndLazyOrEagerUpdates)
{
    bounded::VertexQueue q(5, true);
    q.put(3, 2.0);
    q.put(1, 2.0);  // ties with 3: the lower index first
    q.put(4, 1.0);
    q.put(4, 5.0);                                      // replaces 4's entry
    q.put(2, std::numeric_limits<double>::infinity());  // no entry
    q.put(0, 0.5);
    q.drop(0);
    std::uint32_t u = 9;
    double key = 0;
    bool stale = true;
    ASSERT_TRUE(q.pop(u, key, stale));
    EXPECT_EQ(u, 1u);
    EXPECT_EQ(key, 2.0);
    EXPECT_FALSE(stale);
    // Lazy: a queued vertex is marked stale, one without an entry is to be evaluated now.
    EXPECT_FALSE(q.changed_near(3));
    EXPECT_TRUE(q.changed_near(2));
    EXPECT_TRUE(q.changed_near(1));  // popped: no entry any more
    ASSERT_TRUE(q.pop(u, key, stale));
    EXPECT_EQ(u, 3u);
    EXPECT_TRUE(stale);
    ASSERT_TRUE(q.pop(u, key, stale));
    EXPECT_EQ(u, 4u);
    EXPECT_EQ(key, 5.0);
    EXPECT_FALSE(q.pop(u, key, stale));

    bounded::VertexQueue eager(2, false);
    eager.put(0, 1.0);
    EXPECT_TRUE(eager.changed_near(0));  // always evaluated at once
    ASSERT_TRUE(eager.pop(u, key, stale));
    EXPECT_FALSE(stale);
}

TEST(JadeTest, ClosedManifoldsKeepTopologyAndNoFaceFlips)
{
    for (const char* name : {"fandisk.off", "rocker-arm.off", "fertility.off"}) {
        MESHDIFF_REQUIRE_DATA(name);
        const TriangleMesh in = load_data_mesh(name);
        const SimplifyResult r = run_faces(in, in.n_faces() / 4);
        expect_valid_result(in, r);
        expect_same_closed_topology(in, r.mesh);
        expect_faces_near(r, in.n_faces() / 4);
        EXPECT_LT(max_normal_deviation_deg(in, r.mesh), 90.0) << name;
        const double d = vertex_distance(in, r.mesh);
        EXPECT_LE(d, r.reported_error * (1 + 1e-12) + 1e-300) << name;
    }
}

TEST(JadeTest, TrackedErrorBoundsEveryInputVertexAndIsTight)
{
    for (const char* name : {"cow.off", "footbones.ply", "bun_zipper_res2.ply"}) {
        MESHDIFF_REQUIRE_DATA(name);
        const TriangleMesh in = load_data_mesh(name);
        // Both update orders: the bound holds whatever order the removals come in.
        for (bool eager : {false, true}) {
            const SimplifyResult r = run_faces(in, in.n_faces() / 8, eager);
            expect_valid_result(in, r);
            const double d = vertex_distance(in, r.mesh);
            EXPECT_LE(d, r.reported_error * (1 + 1e-12)) << name << " eager " << eager;
            // Each removed vertex is measured against the face it was given, so the tracked
            // maximum is the true one wherever that face is also the nearest.
            EXPECT_GE(d, 0.5 * r.reported_error) << name << " eager " << eager;
            EXPECT_GT(r.reported_error, 0.0) << name << " eager " << eager;
            expect_faces_near(r, in.n_faces() / 8);
        }
    }
}

TEST(JadeTest, ReachesFaceTargets)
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
        const SimplifyResult r = run_faces(in, t.faces);
        expect_valid_result(in, r);
        expect_faces_near(r, t.faces);
        EXPECT_TRUE(r.warnings.empty()) << t.name << ": " << r.warnings.front();
    }
}

TEST(JadeTest, MaxErrorTargetKeepsEveryInputVertexWithinIt)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh in = load_data_mesh("fandisk.off");
    const double e = 0.002 * bounding_box(in).diagonal();
    jade::Settings s;
    s.max_error = e;
    const SimplifyResult r = jade::simplify(in, s);
    expect_valid_result(in, r);
    EXPECT_LE(r.reported_error, e);
    EXPECT_LE(vertex_distance(in, r.mesh), e);
    EXPECT_LT(r.mesh.n_faces(), in.n_faces() / 4);
    EXPECT_TRUE(r.warnings.empty());
}

TEST(JadeTest, WarnsWhenTheTargetCannotBeReached)
{
    // A closed surface cannot go below a tetrahedron's 4 faces.
    const TriangleMesh in = shapes::icosphere(1.0, 1);
    const SimplifyResult r = run_faces(in, 2);
    expect_valid_result(in, r);
    EXPECT_GE(r.mesh.n_faces(), 4u);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("target 2 faces not reached: " + std::to_string(r.mesh.n_faces()) +
                                 " faces"),
              std::string::npos)
        << r.warnings[0];
    expect_same_closed_topology(in, r.mesh);
}

TEST(JadeTest, SameInputSameOutputAndTheInputIsUntouched)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh in = load_data_mesh("cow.off");
    const TriangleMesh copy = in;
    const SimplifyResult a = run_faces(in, 800);
    const SimplifyResult b = run_faces(in, 800);
    test::expect_same_result(a, b);
    EXPECT_EQ(in.positions, copy.positions);
    EXPECT_EQ(in.faces, copy.faces);
    for (std::size_t v = 0; v < a.mesh.n_vertices(); ++v)
        ASSERT_EQ(a.mesh.positions[v], in.positions[a.vertex_origin[v]]);
}

TEST(JadeTest, TheSameResultAtAnyThreadCount)
{
    // The evaluations at the start run at once; they read only, so the threads cannot matter.
    MESHDIFF_REQUIRE_DATA("bun_zipper_res3.ply");
    const TriangleMesh in = load_data_mesh("bun_zipper_res3.ply");
    for (bool eager : {false, true}) {
        jade::Settings s;
        s.target_faces = in.n_faces() / 5;
        s.eager_updates = eager;
        s.threads = 1;
        const SimplifyResult one = jade::simplify(in, s);
        s.threads = 2;
        test::expect_same_result(one, jade::simplify(in, s));
    }
}

TEST(JadeTest, NonManifoldInputsGiveAResult)
{
    for (const char* name : {"Spider_binary.stl", "bun_zipper_res4.ply", "bun_zipper_res3.ply"}) {
        MESHDIFF_REQUIRE_DATA(name);
        const TriangleMesh in = load_data_mesh(name);
        const SimplifyResult r = run_faces(in, in.n_faces() / 4);
        expect_valid_result(in, r);
        EXPECT_LT(r.mesh.n_faces(), in.n_faces()) << name;
        EXPECT_LE(vertex_distance(in, r.mesh), r.reported_error * (1 + 1e-12)) << name;
    }
}

TEST(JadeTest, PluginTakesRatioAndMaxErrorTargets)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, "jade");
    const Simplifier& simplifier = registry.simplifier(info);
    const TriangleMesh in = shapes::torus(1.0, 0.3, 48, 24);
    const ParamSet params = Registry::params_for(info, {});
    const SimplifyResult ratio =
        simplifier.simplify(in, {SimplifyTarget::Kind::Ratio, 0.25}, params, Progress::none());
    expect_faces_near(ratio, in.n_faces() / 4);
    expect_same_closed_topology(in, ratio.mesh);
    const SimplifyResult bound =
        simplifier.simplify(in, {SimplifyTarget::Kind::MaxError, 0.01}, params, Progress::none());
    EXPECT_LE(bound.reported_error, 0.01);
    EXPECT_LE(vertex_distance(in, bound.mesh), 0.01);
    EXPECT_LT(bound.mesh.n_faces(), in.n_faces() / 2);
}

}  // namespace
}  // namespace meshdiff

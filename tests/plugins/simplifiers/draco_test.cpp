// SPDX-License-Identifier: MIT
#include "draco_coder.h"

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
namespace dc = meshdiff::draco_coder;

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

// Each decoded vertex lies within the quantization bound of the input vertex it maps to.
double max_origin_displacement(const TriangleMesh& input, const SimplifyResult& r)
{
    double worst = 0;
    for (std::size_t i = 0; i < r.mesh.n_vertices(); ++i)
        worst = std::max(worst, norm(r.mesh.positions[i] - input.positions[r.vertex_origin[i]]));
    return worst;
}

class RealMesh : public ::testing::TestWithParam<const char*>
{
};

}  // namespace

// Draco keeps the face count, so a 10% face target is not reached: it warns and returns the
// decoded mesh, each vertex within the bound of its origin, with the stream's size in bytes.
TEST_P(RealMesh, KeepsFacesAndWarns)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    const TriangleMesh input = test::load_data_mesh(GetParam());
    const TriangleMesh copy = input;
    const std::size_t target = input.n_faces() / 10;
    const SimplifyResult r = dc::simplify(input, faces(double(target)), {}, Progress::none());
    test::expect_valid_result(input, r);
    EXPECT_EQ(r.mesh.n_faces(), input.n_faces());
    EXPECT_TRUE(
        has_warning(r, "Draco does not reduce faces, kept " + std::to_string(input.n_faces())));
    EXPECT_LE(max_origin_displacement(input, r), r.reported_error);
    EXPECT_GT(r.compressed_bytes, 0u);
    EXPECT_LT(r.compressed_bytes, input.n_faces() * 12);  // far below a raw index buffer
    std::cout << GetParam() << ": " << r.compressed_bytes << " bytes at 11 bits, bound "
              << r.reported_error << ", worst vertex " << max_origin_displacement(input, r) << "\n";
    EXPECT_EQ(input.positions, copy.positions);
    EXPECT_EQ(input.faces, copy.faces);
}

INSTANTIATE_TEST_SUITE_P(Draco, RealMesh,
                         ::testing::Values("cow.off", "fandisk.off", "footbones.ply",
                                           "armadillo.obj"),
                         [](const auto& info) { return test::param_name(info.param); });

// The bound is proven (see draco_coder.h): the measured Hausdorff distance both ways stays below
// it at every bit depth, and fewer bits give a smaller stream and a larger error.
TEST(Draco, BoundHoldsAgainstMeasuredHausdorff)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh input = test::load_data_mesh("cow.off");
    std::uint64_t previous_bytes = 0;
    for (int bits : {6, 8, 11, 14}) {
        dc::Settings s;
        s.quantization_bits = bits;
        const SimplifyResult r =
            dc::simplify(input, {SimplifyTarget::Kind::Ratio, 1.0}, s, Progress::none());
        const test::HausdorffUpper h = test::hausdorff_upper(input, r.mesh, 1e-7);
        std::cout << bits << " bits: " << r.compressed_bytes << " bytes, bound " << r.reported_error
                  << ", hausdorff in->out " << h.a_to_b << ", out->in " << h.b_to_a
                  << ", worst vertex " << max_origin_displacement(input, r) << "\n";
        EXPECT_LE(h.symmetric(), r.reported_error);
        EXPECT_GE(h.symmetric(), 0.1 * r.reported_error);  // the bound is not loose by 10x
        EXPECT_LE(max_origin_displacement(input, r), r.reported_error);
        EXPECT_GT(r.compressed_bytes, previous_bytes);
        previous_bytes = r.compressed_bytes;
        EXPECT_TRUE(r.warnings.empty());
    }
}

// The bound's formula on a cube of side 2: largest side 2, step 2 / (2^b - 1).
TEST(Draco, BoundFormula)
{
    const TriangleMesh cube = shapes::cube(2.0, 1);
    for (int bits : {1, 4, 11, 20}) {
        const double step = 2.0 / double((1u << bits) - 1);
        const double slack = std::sqrt(3.0) * 8 * std::ldexp(1.0, -24) * (1.0 + 2.0);
        EXPECT_NEAR(dc::quantization_bound(cube, bits), std::sqrt(3.0) * step / 2 + slack, 1e-15);
    }
    EXPECT_THROW(dc::quantization_bound(cube, 0), ParamError);
    EXPECT_THROW(dc::quantization_bound(cube, 31), ParamError);
}

// vertex_origin is found by the id stream, not by proximity: at 2 bits many input vertices
// share a grid point, yet each decoded vertex maps to one whose quantized position it has.
TEST(Draco, VertexOriginAtCoarseQuantization)
{
    const TriangleMesh sphere = shapes::icosphere(1.0, 3);
    dc::Settings s;
    s.quantization_bits = 2;
    const SimplifyResult r =
        dc::simplify(sphere, {SimplifyTarget::Kind::Ratio, 1.0}, s, Progress::none());
    test::expect_valid_result(sphere, r);
    EXPECT_EQ(r.mesh.n_faces(), sphere.n_faces());
    EXPECT_FALSE(has_warning(r, "matched by decoded position"));  // the exact id path was taken
    EXPECT_LE(max_origin_displacement(sphere, r), r.reported_error);
    // Exactly: the face corners of the decoded mesh are the input faces' origins, as a set of
    // triangles (the decoded mesh has the input connectivity up to vertex order).
    std::vector<std::array<std::uint32_t, 3>> in, out;
    for (const Face& f : sphere.faces) {
        std::array<std::uint32_t, 3> t{f[0], f[1], f[2]};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        in.push_back(t);
    }
    for (const Face& f : r.mesh.faces) {
        std::array<std::uint32_t, 3> t{r.vertex_origin[f[0]], r.vertex_origin[f[1]],
                                       r.vertex_origin[f[2]]};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
    }
    std::sort(in.begin(), in.end());
    std::sort(out.begin(), out.end());
    EXPECT_EQ(in, out);
}

TEST(Draco, VertexOriginKeepsConnectivityOnRealMesh)
{
    MESHDIFF_REQUIRE_DATA("fandisk.off");
    const TriangleMesh input = test::load_data_mesh("fandisk.off");
    const SimplifyResult r = dc::simplify(input, faces(1e9), {}, Progress::none());
    std::vector<std::array<std::uint32_t, 3>> in, out;
    for (const Face& f : input.faces) {
        std::array<std::uint32_t, 3> t{f[0], f[1], f[2]};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        in.push_back(t);
    }
    for (const Face& f : r.mesh.faces) {
        std::array<std::uint32_t, 3> t{r.vertex_origin[f[0]], r.vertex_origin[f[1]],
                                       r.vertex_origin[f[2]]};
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
    }
    std::sort(in.begin(), in.end());
    std::sort(out.begin(), out.end());
    EXPECT_EQ(in, out);
}

TEST(Draco, MaxErrorBelowBoundWarns)
{
    const TriangleMesh sphere = shapes::icosphere(1.0, 2);
    const double bound = dc::quantization_bound(sphere, 11);
    const SimplifyResult ok =
        dc::simplify(sphere, {SimplifyTarget::Kind::MaxError, 2 * bound}, {}, Progress::none());
    EXPECT_TRUE(ok.warnings.empty());
    const SimplifyResult low =
        dc::simplify(sphere, {SimplifyTarget::Kind::MaxError, bound / 2}, {}, Progress::none());
    EXPECT_TRUE(has_warning(low, "not guaranteed"));
}

TEST(Draco, Deterministic)
{
    MESHDIFF_REQUIRE_DATA("cow.off");
    const TriangleMesh input = test::load_data_mesh("cow.off");
    const SimplifyResult a = dc::simplify(input, faces(1000), {}, Progress::none());
    const SimplifyResult b = dc::simplify(input, faces(1000), {}, Progress::none());
    test::expect_same_result(a, b);
}

class Degenerate : public ::testing::TestWithParam<const char*>
{
};

// Non-manifold and degenerate input: Draco's edgebreaker splits what it must; the decoded mesh
// still maps every vertex to an input vertex within the bound.
TEST_P(Degenerate, GivesAResult)
{
    MESHDIFF_REQUIRE_DATA(GetParam());
    const TriangleMesh input = test::load_data_mesh(GetParam());
    const SimplifyResult r =
        dc::simplify(input, {SimplifyTarget::Kind::Ratio, 1.0}, {}, Progress::none());
    test::expect_valid_result(input, r);
    EXPECT_LE(max_origin_displacement(input, r), r.reported_error);
    std::cout << GetParam() << ": " << input.n_faces() << " -> " << r.mesh.n_faces() << " faces, "
              << input.n_vertices() << " -> " << r.mesh.n_vertices() << " vertices\n";
}

INSTANTIATE_TEST_SUITE_P(Draco, Degenerate,
                         ::testing::Values("Spider_binary.stl", "bun_zipper_res2.ply",
                                           "bun_zipper_res3.ply", "bun_zipper_res4.ply"),
                         [](const auto& info) { return test::param_name(info.param); });

TEST(Draco, OnlyRepeatedCornersIsAClearError)
{
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}};
    m.faces = {{0, 0, 1}};
    const std::string msg = test::error_message<InvalidInputError>(
        [&] { dc::simplify(m, faces(1), {}, Progress::none()); });
    EXPECT_NE(msg.find("three distinct corners"), std::string::npos) << msg;
}

TEST(Draco, PluginLoadsAndRuns)
{
    Registry registry;
    registry.load_directory(test::plugin_dir());
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, "draco");
    EXPECT_EQ(info.id, "simplifier.draco");
    const ParamSet params = Registry::params_for(info, {});
    const TriangleMesh sphere = shapes::icosphere(1.0, 3);
    const SimplifyResult r = registry.simplifier(info).simplify(
        sphere, {SimplifyTarget::Kind::Ratio, 1.0}, params, Progress::none());
    test::expect_valid_result(sphere, r);
    EXPECT_EQ(r.mesh.n_faces(), sphere.n_faces());
    EXPECT_GT(r.compressed_bytes, 0u);
}

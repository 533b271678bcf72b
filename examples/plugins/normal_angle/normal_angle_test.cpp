// SPDX-License-Identifier: MIT
// metric.normal_angle: an analytic truth (two planes at a known angle), an identity (a mesh
// against itself) and the plugin contract.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <meshdiff/comparison.h>
#include <meshdiff/geometry.h>
#include <meshdiff/shapes.h>
#include <meshdiff/testing.h>

#include "normal_angle.h"

namespace {

std::vector<double> run(const meshdiff::TriangleMesh& base, const meshdiff::TriangleMesh& other)
{
    meshdiff::Comparison cmp(base, other);
    return normal_angle::angles_deg(cmp.base_vertex_normals(), other, cmp.other_vertex_normals(),
                                    cmp.pairs(), 0, meshdiff::Progress::none());
}

}  // namespace

TEST(NormalAngle, PlanesTiltedByTwelveDegrees)
{
    const auto base = meshdiff::shapes::plane_grid(20, 20, 1.0);
    auto other = base;
    const double t = 12 * std::numbers::pi / 180;
    for (auto& p : other.positions) {
        p = {p.x, p.y * std::cos(t) - p.z * std::sin(t), p.y * std::sin(t) + p.z * std::cos(t)};
    }
    for (double a : run(base, other)) {
        EXPECT_NEAR(a, 12.0, 1e-9);
    }
}

TEST(NormalAngle, AMeshAgainstItselfIsZero)
{
    const auto m = meshdiff::shapes::torus(1.0, 0.3, 48, 24);
    for (double a : run(m, m)) {
        EXPECT_EQ(a, 0.0);
    }
}

TEST(NormalAngle, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

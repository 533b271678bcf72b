// SPDX-License-Identifier: MIT
// simplifier.vertex_clustering: analytic truths on a cube grid and a sphere, and the contract.
#include <cmath>

#include <gtest/gtest.h>

#include <meshdiff/shapes.h>
#include <meshdiff/testing.h>

#include "vertex_clustering.h"

TEST(VertexClustering, FineCellsKeepTheMesh)
{
    const auto m = meshdiff::shapes::icosphere(1.0, 3);
    const auto r = vertex_clustering::cluster(m, 1e-6, meshdiff::Progress::none());
    EXPECT_EQ(r.mesh.n_faces(), m.n_faces());
    EXPECT_EQ(r.reported_error, 0.0);
}

TEST(VertexClustering, NoVertexMovesFartherThanTheCellDiagonal)
{
    const auto m = meshdiff::shapes::icosphere(1.0, 5);
    const double cell = 0.1;
    const auto r = vertex_clustering::cluster(m, cell, meshdiff::Progress::none());
    EXPECT_LT(r.mesh.n_faces(), m.n_faces());
    EXPECT_LE(r.reported_error, std::sqrt(3.0) * cell);
    for (const auto& p : r.mesh.positions) {
        // Means of points on the unit sphere within one cell lie inside it, near the surface.
        EXPECT_LE(std::sqrt(dot(p, p)), 1.0 + 1e-12);
        EXPECT_GE(std::sqrt(dot(p, p)), 1.0 - std::sqrt(3.0) * cell);
    }
}

TEST(VertexClustering, FaceTargetWithinTenPercent)
{
    const auto m = meshdiff::shapes::icosphere(1.0, 5);
    const auto r = vertex_clustering::simplify_to_faces(m, 2000, meshdiff::Progress::none());
    EXPECT_NEAR(static_cast<double>(r.mesh.n_faces()), 2000.0, 200.0);
}

TEST(VertexClustering, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

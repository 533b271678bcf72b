// SPDX-License-Identifier: MIT
#include "meshdiff/projection_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include "meshdiff/mesh.h"
#include "meshdiff/shapes.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

using namespace meshdiff;

namespace {

// Rounding slack of a distance that two different code paths compute.
constexpr double eps = 1e-12;

}  // namespace

TEST(ProjectionBound, TriangleOverFineParallelGridGivesItsHeight)
{
    const TriangleMesh grid = shapes::plane_grid(16, 16);
    const FaceSides adjacency{MeshAdjacency(grid)};
    ProjectionScratch scratch;
    // A face under (0.2, 0.2): the search starts there.
    const std::array<std::uint32_t, 3> seeds{2 * (3 * 16 + 3), no_face, no_face};
    const double u = projection_bound(grid, adjacency, {0.2, 0.2, 0.05}, {0.6, 0.3, 0.05},
                                      {0.3, 0.7, 0.05}, seeds, 0, HUGE_VAL, scratch);
    EXPECT_NEAR(u, 0.05, eps);
    // Tilted: the bound is the largest height of the fine surface over the triangle's plane.
    // Tilted: the largest height of the grid over the triangle's plane, measured along its
    // normal n: corner b, 0.04 above the grid, gives 0.04 / cos(angle of n to z).
    const Vec3 a{0.2, 0.2, 0.0}, b{0.6, 0.3, 0.04}, c{0.3, 0.7, 0.0};
    const double v = projection_bound(grid, adjacency, a, b, c, seeds, 0, HUGE_VAL, scratch);
    const Vec3 n = normalized(cross(b - a, c - a));
    EXPECT_NEAR(v, 0.04 / std::abs(n.z), eps);
}

TEST(ProjectionBound, UncoveredTrianglesAreNotCertified)
{
    const TriangleMesh grid = shapes::plane_grid(10, 10);
    const FaceSides adjacency{MeshAdjacency(grid)};
    ProjectionScratch scratch;
    const std::array<std::uint32_t, 3> seeds{0, 0, 0};
    // Reaches past the grid's border: part of it is over nothing.
    EXPECT_EQ(projection_bound(grid, adjacency, {0.5, 0.5, 0.1}, {1.2, 0.5, 0.1}, {0.5, 0.9, 0.1},
                               seeds, 0, HUGE_VAL, scratch),
              HUGE_VAL);
    // Perpendicular to the grid: zero projected area.
    EXPECT_EQ(projection_bound(grid, adjacency, {0.5, 0.5, 0.1}, {0.7, 0.5, 0.1}, {0.6, 0.5, 0.3},
                               seeds, 0, HUGE_VAL, scratch),
              HUGE_VAL);
    // A hole under the triangle.
    TriangleMesh holed = grid;
    holed.faces.erase(holed.faces.begin() + 2 * (5 * 10 + 5));
    const FaceSides holed_adjacency{MeshAdjacency(holed)};
    EXPECT_EQ(projection_bound(holed, holed_adjacency, {0.3, 0.3, 0.1}, {0.8, 0.4, 0.1},
                               {0.4, 0.8, 0.1}, seeds, 0, HUGE_VAL, scratch),
              HUGE_VAL);
    // A zero-area triangle.
    EXPECT_EQ(projection_bound(grid, adjacency, {0.3, 0.3, 0.1}, {0.5, 0.5, 0.1}, {0.7, 0.7, 0.1},
                               seeds, 0, HUGE_VAL, scratch),
              HUGE_VAL);
}

TEST(ProjectionBound, NeverBelowTheSampledMaximum)
{
    // Random triangles around a noisy torus: wherever the projection certifies a bound, it is
    // at least the brute-force maximum of the distance over a dense sample of the triangle.
    const TriangleMesh other = test::radial_noise(shapes::torus(1.0, 0.35, 40, 20), 0.02, 5);
    TriangleMesh flipped = other;  // half the faces the other way round: still valid
    for (std::size_t f = 0; f < flipped.faces.size(); f += 2) {
        std::swap(flipped.faces[f][1], flipped.faces[f][2]);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (const TriangleMesh* mesh : {&other, static_cast<const TriangleMesh*>(&flipped)}) {
        const FaceSides adjacency{MeshAdjacency(*mesh)};
        const TriangleBvh index(*mesh);
        ProjectionScratch scratch;
        int certified = 0;
        for (int trial = 0; trial < 300; ++trial) {
            // A point near the surface and a triangle of random size and tilt around it.
            const Vec3 centre = mesh->positions[rng() % mesh->n_vertices()] +
                                Vec3{unit(rng), unit(rng), unit(rng)} * 0.05;
            const double size = 0.02 + 0.2 * (unit(rng) + 1) / 2;
            Vec3 corner[3];
            for (Vec3& p : corner) {
                p = centre + Vec3{unit(rng), unit(rng), unit(rng)} * size;
            }
            const std::array<std::uint32_t, 3> seeds{index.closest(corner[0]).face,
                                                     index.closest(corner[1]).face,
                                                     index.closest(corner[2]).face};
            const double u = projection_bound(*mesh, adjacency, corner[0], corner[1], corner[2],
                                              seeds, 0, HUGE_VAL, scratch);
            if (u == HUGE_VAL) {
                continue;
            }
            ++certified;
            double sampled = 0;
            const int n = 24;
            for (int i = 0; i <= n; ++i) {
                for (int j = 0; i + j <= n; ++j) {
                    const double s = double(i) / n, t = double(j) / n;
                    const Vec3 p = corner[0] * (1 - s - t) + corner[1] * s + corner[2] * t;
                    sampled = std::max(sampled, index.closest(p).distance);
                }
            }
            EXPECT_GE(u, sampled - eps) << "trial " << trial;
        }
        EXPECT_GT(certified, 100) << (mesh == &other ? "as generated" : "half flipped");
    }
}

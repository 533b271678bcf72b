// SPDX-License-Identifier: MIT
#include "meshdiff/closest_point.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "closest_point_oracle.h"

using namespace meshdiff;
using test::brute_triangle_distance;
using test::expect_rel;

TEST(ClosestPointOnTriangle, RegionsAndBarycentrics)
{
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
    auto r = closest_point_on_triangle({0.25, 0.25, 2}, a, b, c);
    EXPECT_DOUBLE_EQ(r.distance, 2);
    EXPECT_DOUBLE_EQ(r.bary[1], 0.25);
    EXPECT_DOUBLE_EQ(r.bary[2], 0.25);
    r = closest_point_on_triangle({-1, -1, 0}, a, b, c);
    EXPECT_EQ(r.point(a, b, c), a);  // exact at a corner
    r = closest_point_on_triangle({0.5, -3, 4}, a, b, c);
    EXPECT_DOUBLE_EQ(r.distance, 5);
    EXPECT_DOUBLE_EQ(r.bary[1], 0.5);
    r = closest_point_on_triangle({1, 1, 0}, a, b, c);
    EXPECT_NEAR(r.distance, std::sqrt(0.5), 1e-15);
    // The point from the barycentrics is the one the distance was measured to.
    EXPECT_NEAR(norm(r.point(a, b, c) - Vec3{0.5, 0.5, 0}), 0, 1e-15);
    EXPECT_NEAR(norm(r.point(a, b, c) - Vec3{1, 1, 0}), r.distance, 1e-15);
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesAreNeverNaN)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    const Vec3 a{0, 0, 0}, b{1, 1, 1};
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        // Zero area: collinear, and all three corners equal.
        const auto col = closest_point_on_triangle(p, a, b, 0.5 * b);
        expect_rel(col.distance, brute_triangle_distance(p, a, b, 0.5 * b));
        const auto pt = closest_point_on_triangle(p, a, a, a);
        expect_rel(pt.distance, norm(p));
        // A needle: 1e-9 wide.
        const Vec3 c{0.5, 0.5, 0.5 + 1e-9};
        expect_rel(closest_point_on_triangle(p, a, b, c).distance,
                   brute_triangle_distance(p, a, b, c));
    }
}

// Thin triangles of every kind (rounding-collinear corners, needles from 1e-3 to 1e-15 wide,
// caps): Ericson's region tests cancel there, so the core takes edges and an edge-function
// inside test instead. A unit triangle of area 1e-17 was once off by 1e-4.

TEST(ClosestPointOnTriangle, ThinTrianglesAgreeWithTheIndependentComputation)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 20000; ++i) {
        const Vec3 a{u(rng), u(rng), u(rng)}, p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
        const Vec3 b{u(rng), u(rng), u(rng)};
        const Vec3 side{u(rng), u(rng), u(rng)};
        Vec3 c;
        switch (i % 4) {
            case 0:  // collinear up to rounding: area ~1e-17
                c = a + (b - a) * 0.3;
                break;
            case 1:  // a needle of width 10^-(3..15)
                c = a + (b - a) * 0.7 + side * std::pow(10.0, -3 - (i / 4) % 13);
                break;
            case 2:  // a cap: the third corner just off the far end
                c = b + (b - a) * 0.2 + side * 1e-9;
                break;
            default:  // two corners nearly equal
                c = a + side * 1e-12;
                break;
        }
        expect_rel(closest_point_on_triangle(p, a, b, c).distance,
                   brute_triangle_distance(p, a, b, c));
        expect_rel(closest_point_on_triangle(p, c, a, b).distance,
                   brute_triangle_distance(p, a, b, c));
    }
}

// SPDX-License-Identifier: MIT
#include "meshdiff/shapes.h"

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include "meshdiff/errors.h"

using namespace meshdiff;

using test::closed_and_oriented;

TEST(Shapes, IcosphereCountsAndConvergingArea)
{
    double previous_error = 1e9;
    for (int k = 0; k <= 5; ++k) {
        const auto m = shapes::icosphere(2.0, k);
        EXPECT_EQ(m.n_faces(), 20u << (2 * k));
        EXPECT_EQ(m.n_vertices(), 10u * (1u << (2 * k)) + 2);
        EXPECT_TRUE(closed_and_oriented(m));
        EXPECT_EQ(test::closed_euler_characteristic(m), 2);
        for (const Vec3& p : m.positions) {
            EXPECT_NEAR(norm(p), 2.0, 1e-12);
        }
        // An inscribed polyhedron: area and volume approach the sphere's from below.
        const double err = shapes::sphere_area(2.0) - test::total_area(m);
        EXPECT_GT(err, 0);
        EXPECT_LT(err, previous_error);
        previous_error = err;
        EXPECT_LT(test::enclosed_volume(m), shapes::sphere_volume(2.0));
    }
    EXPECT_LT(previous_error / shapes::sphere_area(2.0), 2e-3);
}

TEST(Shapes, UvSphereIsClosedWithOutwardNormals)
{
    const auto m = shapes::uv_sphere(1.5, 24, 12);
    EXPECT_EQ(m.n_faces(), 2u * 24 * 11);
    EXPECT_TRUE(closed_and_oriented(m));
    EXPECT_EQ(test::closed_euler_characteristic(m), 2);
    EXPECT_GT(test::enclosed_volume(m), 0.95 * shapes::sphere_volume(1.5));
    EXPECT_LT(test::enclosed_volume(m), shapes::sphere_volume(1.5));
}

TEST(Shapes, TorusGenusOneAndConvergingAreaVolume)
{
    const auto m = shapes::torus(2.0, 0.5, 200, 100);
    EXPECT_TRUE(closed_and_oriented(m));
    EXPECT_EQ(test::closed_euler_characteristic(m), 0);
    EXPECT_NEAR(test::total_area(m), shapes::torus_area(2.0, 0.5),
                1e-3 * shapes::torus_area(2.0, 0.5));
    EXPECT_NEAR(test::enclosed_volume(m), shapes::torus_volume(2.0, 0.5),
                1e-3 * shapes::torus_volume(2.0, 0.5));
}

TEST(Shapes, TorusCurvatureFormulas)
{
    // Outer equator: K = 1/(r(R+r)), H = (R+2r)/(2r(R+r)); inner equator: K < 0.
    EXPECT_DOUBLE_EQ(shapes::torus_gaussian_curvature(2, 0.5, 0), 1 / (0.5 * 2.5));
    EXPECT_DOUBLE_EQ(shapes::torus_mean_curvature(2, 0.5, 0), 3.0 / (2 * 0.5 * 2.5));
    EXPECT_LT(shapes::torus_gaussian_curvature(2, 0.5, shapes::pi), 0);
    EXPECT_NEAR(shapes::torus_tube_angle(2, {2.5, 0, 0}), 0, 1e-15);
    EXPECT_NEAR(shapes::torus_tube_angle(2, {0, 2, 0.5}), shapes::pi / 2, 1e-15);
}

TEST(Shapes, CubeExactAreaAndVolume)
{
    for (int n : {1, 3, 8}) {
        const auto m = shapes::cube(2.0, n);
        EXPECT_EQ(m.n_faces(), 12u * n * n);
        EXPECT_EQ(m.n_vertices(), 6u * n * n + 2);
        EXPECT_TRUE(closed_and_oriented(m));
        EXPECT_NEAR(test::total_area(m), 24.0, 1e-12);
        EXPECT_NEAR(test::enclosed_volume(m), 8.0, 1e-12);
    }
}

TEST(Shapes, PlaneGridUnitAreaUpNormals)
{
    const auto m = shapes::plane_grid(7, 5, 1.0);
    EXPECT_EQ(m.n_faces(), 70u);
    EXPECT_EQ(m.n_vertices(), 48u);
    EXPECT_NEAR(test::total_area(m), 1.0, 1e-14);
    for (const Face& f : m.faces) {
        const Vec3 n =
            cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]);
        EXPECT_GT(n.z, 0);
    }
}

TEST(Shapes, BadArgumentsThrow)
{
    EXPECT_THROW(shapes::icosphere(-1, 2), InvalidInputError);
    EXPECT_THROW(shapes::torus(0.2, 0.5), InvalidInputError);
    EXPECT_THROW(shapes::plane_grid(0, 3), InvalidInputError);
}

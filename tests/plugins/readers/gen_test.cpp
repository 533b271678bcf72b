// SPDX-License-Identifier: MIT
#include "gen.h"

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include "bumpy.h"
#include "isosurface.h"
#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;

using test::closed_and_oriented;

TEST(Isosurface, SphereFieldGivesAClosedSphereOfTheRightVolume)
{
    const auto sphere = [](const Vec3& p) { return 1.0 - norm(p); };  // inside r < 1
    double previous = 1e9;
    for (int res : {16, 32, 64}) {
        const auto m = gen::marching_tetrahedra(sphere, 0.0, -1.3, 1.3, res);
        EXPECT_TRUE(closed_and_oriented(m));
        EXPECT_EQ(static_cast<long>(m.n_vertices()) - static_cast<long>(m.n_faces()) / 2, 2);
        const double err = std::abs(test::enclosed_volume(m) - shapes::sphere_volume(1.0));
        EXPECT_LT(err, previous);
        previous = err;
        // Linear interpolation of the distance field along a grid edge of length <= sqrt(3) h
        // is off by at most the edge's sagitta, (sqrt(3) h)^2 / 8 for a unit sphere.
        const double h = 2.6 / res;
        for (const Vec3& p : m.positions) {
            EXPECT_NEAR(norm(p), 1.0, 3 * h * h / 8);
        }
    }
    EXPECT_LT(previous / shapes::sphere_volume(1.0), 5e-3);
}

TEST(Isosurface, DemoFieldIsAClosedManifoldOfAbout40kTriangles)
{
    ParamSet p(gen::generator_params());
    const auto m = gen::generate("gen:isosurface", p);
    EXPECT_TRUE(closed_and_oriented(m));
    EXPECT_GT(m.n_faces(), 35000u);
    EXPECT_LT(m.n_faces(), 45000u);
    EXPECT_GT(test::enclosed_volume(m), 0);  // outward normals
    // Three closed components, one a handle: chi = 2 + 2 + 0.
    EXPECT_EQ(static_cast<long>(m.n_vertices()) - static_cast<long>(m.n_faces()) / 2, 4);
}

TEST(Generator, EveryShapeAndUnknownName)
{
    ParamSet p(gen::generator_params());
    for (const char* name : {"sphere", "icosphere", "torus", "cube", "plane"}) {
        EXPECT_GT(gen::generate(std::string("gen:") + name, p).n_faces(), 0u) << name;
    }
    p.set("subdivisions", std::int64_t{1});
    EXPECT_EQ(gen::generate("gen:icosphere?subdivisions=1", p).n_faces(), 80u);
    EXPECT_THROW(gen::generate("gen:teapot", p), InvalidInputError);
    p.set("minor", 2.0);
    EXPECT_THROW(gen::generate("gen:torus", p), InvalidInputError);
}

TEST(Generator, ShapesBeyondTheMemoryAreRefusedBeforeBuilding)
{
    // 1e5 x 1e5 segments is 2e10 triangles (about 0.5 TB): refused at once with the estimate.
    ParamSet p(gen::generator_params());
    p.set("n_major", std::int64_t{100000});
    p.set("n_minor", std::int64_t{100000});
    try {
        gen::generate("gen:torus?n_major=100000&n_minor=100000", p);
        ADD_FAILURE() << "built a 2e10-triangle torus";
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("gen:torus?n_major=100000&n_minor=100000: 2e+10 triangles: needs "
                            "about 552 GB of memory, above the "),
                  std::string::npos)
            << what;
    }
    p.set("slices", std::int64_t{100000});
    p.set("stacks", std::int64_t{100000});
    EXPECT_THROW(gen::generate("gen:sphere", p), InvalidInputError);
    // The isosurface is sampled slab by slab, so its largest grid needs no whole 8.6 GB grid;
    // the slab rewrite gives the same mesh as before (the documented 40,760 triangles).
    ParamSet q(gen::generator_params());
    EXPECT_EQ(gen::generate("gen:isosurface", q).n_faces(), 40760u);
}

TEST(BumpySphere, AnyFrequencyGivesAClosedGeodesicSphere)
{
    for (const int f : {1, 2, 3, 7, 40}) {
        SCOPED_TRACE(f);
        const TriangleMesh m = gen::bumpy_sphere(2.0, f, 0.0, 3, 1);
        EXPECT_EQ(m.n_faces(), 20u * f * f);
        EXPECT_EQ(m.n_vertices(), 10u * f * f + 2);
        EXPECT_TRUE(closed_and_oriented(m));
        EXPECT_EQ(test::closed_euler_characteristic(m), 2);
        EXPECT_GT(test::enclosed_volume(m), 0) << "outward";
        for (const Vec3& p : m.positions) {
            EXPECT_NEAR(norm(p), 2.0, 1e-14);  // amplitude 0: on the sphere
        }
    }
    // Inscribed in the sphere, it converges to its area and volume from below, as h².
    const TriangleMesh fine = gen::bumpy_sphere(1.0, 64, 0.0, 0, 1);
    EXPECT_LT(test::total_area(fine), shapes::sphere_area(1.0));
    EXPECT_NEAR(test::total_area(fine) / shapes::sphere_area(1.0), 1.0, 1e-3);
    EXPECT_NEAR(test::enclosed_volume(fine) / shapes::sphere_volume(1.0), 1.0, 1e-3);
}

TEST(BumpySphere, BumpsStayWithinTheAmplitudeAndFollowTheSeed)
{
    const double a = 0.1;
    const TriangleMesh m = gen::bumpy_sphere(1.0, 30, a, 4, 7);
    double lo = 1e9, hi = 0;
    for (const Vec3& p : m.positions) {
        lo = std::min(lo, norm(p));
        hi = std::max(hi, norm(p));
    }
    // The octaves' amplitudes sum to below 2; a surface of one radius has no bumps.
    EXPECT_GE(lo, 1 - 2 * a);
    EXPECT_LE(hi, 1 + 2 * a);
    EXPECT_GT(hi - lo, 0.05);
    EXPECT_TRUE(closed_and_oriented(m));
    EXPECT_EQ(gen::bumpy_sphere(1.0, 30, a, 4, 7).positions, m.positions);
    EXPECT_NE(gen::bumpy_sphere(1.0, 30, a, 4, 8).positions, m.positions);
    // Through the URI, with the counts known before it is built.
    ParamSet p(gen::generator_params());
    p.set("frequency", std::int64_t{12});
    const auto counts = gen::counts("gen:bumpy?frequency=12", p);
    const TriangleMesh u = gen::generate("gen:bumpy?frequency=12", p);
    ASSERT_TRUE(counts);
    EXPECT_EQ(counts->faces, double(u.n_faces()));
    EXPECT_EQ(counts->vertices, double(u.n_vertices()));
    EXPECT_THROW(gen::bumpy_sphere(1.0, 10, 0.6, 3, 1), InvalidInputError);
}

TEST(Generator, LargeShapesAreAllowedUpTo100MTriangles)
{
    // The ranges (not the shapes: building them is bench/large's job).
    ParamSet p(gen::generator_params());
    EXPECT_NO_THROW(p.set("resolution", std::int64_t{4096}));
    EXPECT_NO_THROW(p.set("frequency", std::int64_t{2237}));
    const auto c = gen::counts("gen:bumpy", p);
    ASSERT_TRUE(c);
    EXPECT_GT(c->faces, 1e8);
    EXPECT_THROW(gen::marching_tetrahedra([](const Vec3&) { return 1.0; }, 0, -1, 1, 4097),
                 InvalidInputError);
}

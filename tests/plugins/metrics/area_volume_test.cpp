// SPDX-License-Identifier: MIT
#include "area_volume.h"

#include <gtest/gtest.h>

#include "meshdiff/shapes.h"

using namespace meshdiff;

TEST(AreaVolume, CubeIsExact)
{
    for (int n : {1, 4}) {
        const auto m = area_volume::measure(shapes::cube(3.0, n));
        EXPECT_NEAR(m.area, 54.0, 1e-12);
        EXPECT_NEAR(m.volume, 27.0, 1e-12);
        EXPECT_NEAR(m.volume_paper, 27.0, 1e-12);
    }
}

TEST(AreaVolume, PaperVolumeEqualsExactOnConvexClosedMeshes)
{
    // Eq. 6 about any point is exact for a closed mesh; the mean of the vertices is one.
    TriangleMesh m = shapes::icosphere(2.0, 3);
    for (auto& p : m.positions) {
        p += Vec3{5, -1, 2};
    }
    const auto r = area_volume::measure(m);
    EXPECT_NEAR(r.volume_paper, r.volume, 1e-12 * r.volume);
    EXPECT_LT(r.volume, shapes::sphere_volume(2.0));
    EXPECT_GT(r.volume, 0.99 * shapes::sphere_volume(2.0));
}

TEST(AreaVolume, TorusConvergesAndInwardMeshIsNegative)
{
    const auto t = area_volume::measure(shapes::torus(2, 0.5, 256, 128));
    EXPECT_NEAR(t.area, shapes::torus_area(2, 0.5), 1e-3 * t.area);
    EXPECT_NEAR(t.volume, shapes::torus_volume(2, 0.5), 1e-3 * t.volume);
    TriangleMesh flipped = shapes::cube();
    for (auto& f : flipped.faces) {
        std::swap(f[1], f[2]);
    }
    EXPECT_NEAR(area_volume::measure(flipped).volume, -1.0, 1e-12);
}

TEST(AreaVolume, ChangePercent)
{
    EXPECT_DOUBLE_EQ(area_volume::change_pct(4, 5), 25.0);
    EXPECT_DOUBLE_EQ(area_volume::change_pct(-4, -5), -25.0);
    EXPECT_EQ(area_volume::change_pct(0, 0), 0.0);
    EXPECT_TRUE(std::isnan(area_volume::change_pct(0, 1)));
}

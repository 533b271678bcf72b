// SPDX-License-Identifier: MIT
// mapping.transparency: alpha from the difference, colour from the colormap.
#include "transparency.h"

#include <cmath>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;
using namespace meshdiff::transparency;

namespace {

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

}  // namespace

TEST(Transparency, AlphaFollowsMinMaxGammaOverTheRange)
{
    const TriangleMesh mesh = shapes::plane_grid(2, 1);  // 6 vertices
    const ScalarField f = field({0, 1, 2, 3, 4, 4});
    TransparencySettings s;
    s.min_alpha = 0.2;
    s.max_alpha = 0.9;
    s.gamma = 2;
    const MappingOutput out = fade_by_value({.mesh = mesh, .field = f}, s);
    ASSERT_EQ(out.colors.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        const double t = f.values[i] / 4;
        EXPECT_NEAR(out.colors[i].a, 0.2 + 0.7 * t * t, 1e-6) << i;
        const Rgba c = mapping::sample(mapping::ColormapId::Rainbow, t);
        EXPECT_EQ(out.colors[i].r, c.r);
        EXPECT_EQ(out.colors[i].g, c.g);
        EXPECT_EQ(out.colors[i].b, c.b);
    }
    EXPECT_EQ(out.ramp.size(), 256u);
}

TEST(Transparency, SignedFieldFadesTowardsZeroAndReverseKeepsAlpha)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({-2, 0, 1, 2}, FieldKind::Signed);
    TransparencySettings s;
    s.colors.colormap = mapping::ColormapId::Coolwarm;
    s.colors.reverse = true;
    s.min_alpha = 0;
    s.max_alpha = 1;
    s.gamma = 0.5;
    const MappingOutput out = fade_by_value({.mesh = mesh, .field = f}, s);
    EXPECT_NEAR(out.colors[0].a, 1, 1e-6);
    EXPECT_NEAR(out.colors[1].a, 0, 1e-6);
    EXPECT_NEAR(out.colors[2].a, std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(out.colors[3].a, 1, 1e-6);
    EXPECT_EQ(out.colors[3].r, mapping::sample(mapping::ColormapId::Coolwarm, 0).r);
}

TEST(Transparency, SpecialValuesStayOpaque)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({0, 1, 1e11, std::nan("")});
    TransparencySettings s;
    s.max_alpha = 0.8;
    const MappingOutput out = fade_by_value({.mesh = mesh, .field = f}, s);
    EXPECT_NEAR(out.colors[2].a, 0.8, 1e-6);
    EXPECT_NEAR(out.colors[3].a, 0.8, 1e-6);
    EXPECT_EQ(out.colors[2].r, mapping::overflow_color.r);
    EXPECT_EQ(out.colors[3].g, mapping::nonfinite_color.g);
    EXPECT_EQ(out.legend.size(), 2u);
}

TEST(Transparency, MinAboveMaxIsParamError)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({0, 1, 2, 3});
    TransparencySettings s;
    s.min_alpha = 0.9;
    s.max_alpha = 0.5;
    EXPECT_THROW(fade_by_value({.mesh = mesh, .field = f}, s), ParamError);
}

// SPDX-License-Identifier: MIT
// The visibility buffer against the renderer it stands in for: the same mesh, camera and
// colours give the same picture, up to where the anti-aliasing samples differ (2×2 ordered
// supersampling against 4× MSAA) on the silhouette.
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/render/visibility_buffer.h"
#include "meshdiff/shapes.h"
#include "gl_fixture.h"

using namespace meshdiff;
using namespace meshdiff::render;

namespace {

// Colours far apart at every corner of every triangle, so that any error in which corner weighs
// how much shows across whole triangles.
std::vector<Rgba> corner_colours(const TriangleMesh& m)
{
    std::vector<Rgba> c(m.n_vertices());
    for (std::size_t i = 0; i < c.size(); ++i) {
        c[i] = {float((i * 37) % 11) / 10, float((i * 53) % 7) / 6, float((i * 19) % 5) / 4, 1};
    }
    return c;
}

struct Difference
{
    double mean = 0;   // mean |Δ| over every channel of every pixel, in 8-bit units
    double large = 0;  // share of pixels with a channel off by more than 24
};

Difference compare(const Image& a, const Image& b)
{
    Difference d;
    std::size_t large = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const Rgba8 p = a.pixels()[i], q = b.pixels()[i];
        const int dr = std::abs(p.r - q.r), dg = std::abs(p.g - q.g), db = std::abs(p.b - q.b),
                  da = std::abs(p.a - q.a);
        d.mean += dr + dg + db + da;
        large += std::max({dr, dg, db, da}) > 24;
    }
    d.mean /= 4.0 * a.pixels().size();
    d.large = double(large) / a.pixels().size();
    return d;
}

}  // namespace

TEST_F(Gl, VisibilityBufferShadesAsTheRendererDraws)
{
    const TriangleMesh sphere = shapes::icosphere(1.0, 1);  // 80 large faces
    GpuMesh gpu(sphere);
    const int w = 160, h = 120;
    const Camera cam = fit_camera(gpu.bounds(), 30, 20, double(w) / h);
    for (Shading shading : {Shading::Smooth, Shading::Flat}) {
        DrawStyle style;
        style.shading = shading;
        const VisibilityBuffer visible(*renderer_, sphere, gpu, cam, style, w, h);
        ASSERT_EQ(visible.width(), w);
        ASSERT_EQ(visible.height(), h);
        for (const std::vector<Rgba>& colors : {std::vector<Rgba>{}, corner_colours(sphere)}) {
            gpu.set_colors(colors);
            const Image drawn = render_to_image(*renderer_, {&gpu}, cam, style, w, h);
            const Image shaded = visible.shade(colors);
            ASSERT_EQ(shaded.width(), w);
            ASSERT_EQ(shaded.height(), h);
            const Difference d = compare(drawn, shaded);
            // Inside the silhouette both evaluate the same shader at nearby points; only edge
            // pixels, a thin ring here, may differ by more than a shade.
            EXPECT_LT(d.mean, 1.5) << int(shading);
            EXPECT_LT(d.large, 0.02) << int(shading);
            // The centre pixel is well inside: equal up to rounding and sample positions.
            const Rgba8 p = drawn.at(w / 2, h / 2), q = shaded.at(w / 2, h / 2);
            EXPECT_NEAR(p.r, q.r, 3);
            EXPECT_NEAR(p.g, q.g, 3);
            EXPECT_NEAR(p.b, q.b, 3);
            // A corner is background in both.
            EXPECT_EQ(shaded.at(0, 0), (Rgba8{255, 255, 255, 255}));
        }
    }
}

TEST_F(Gl, VisibilityBufferCoversOnlyWhatTheRendererStylesAllow)
{
    DrawStyle style;
    EXPECT_TRUE(VisibilityBuffer::can_shade(style, {}));
    EXPECT_TRUE(VisibilityBuffer::can_shade(style, {Rgba{1, 0, 0, 1}}));
    EXPECT_FALSE(VisibilityBuffer::can_shade(style, {Rgba{1, 0, 0, 0.5f}}));
    style.shading = Shading::Wireframe;
    EXPECT_FALSE(VisibilityBuffer::can_shade(style, {}));
    style.shading = Shading::WireframeShaded;
    EXPECT_FALSE(VisibilityBuffer::can_shade(style, {}));

    const TriangleMesh sphere = shapes::icosphere(1.0, 2);
    const GpuMesh gpu(sphere);
    const Camera cam = fit_camera(gpu.bounds(), 0, 0, 1);
    const VisibilityBuffer visible(*renderer_, sphere, gpu, cam, DrawStyle{}, 32, 32);
    EXPECT_THROW(visible.shade(std::vector<Rgba>(3)), InvalidInputError);
    EXPECT_THROW(VisibilityBuffer(*renderer_, sphere, gpu, cam, DrawStyle{}, 0, 32),
                 InvalidInputError);
    EXPECT_THROW(VisibilityBuffer(*renderer_, sphere, gpu, cam, DrawStyle{}, 1 << 20, 32),
                 InvalidInputError);
}

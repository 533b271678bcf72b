// SPDX-License-Identifier: MIT
// A renderer prepared on a background thread draws on the thread that takes it.
#include <gtest/gtest.h>

#include "meshdiff/render/camera.h"
#include "meshdiff/render/prepared_renderer.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/shapes.h"
#include "gl_fixture.h"

using namespace meshdiff;
using namespace meshdiff::render;

TEST_F(Gl, PreparedRendererDrawsOnTheTakingThread)
{
    {
        PreparedRenderer prepared;
        const MeshRenderer& renderer = prepared.take();
        EXPECT_EQ(&renderer, &prepared.take());  // the same one, still current
        const TriangleMesh sphere = shapes::icosphere(1.0, 2);
        const GpuMesh gpu(sphere, std::vector<Rgba>(sphere.n_vertices(), Rgba{1, 0, 0, 1}));
        const Camera cam = fit_camera(gpu.bounds(), 0, 0, 1);
        DrawStyle style;
        style.lighting = false;
        const Image img = render_to_image(renderer, {&gpu}, cam, style, 64, 64);
        EXPECT_EQ(img.at(32, 32), (Rgba8{255, 0, 0, 255}));
        EXPECT_EQ(img.at(0, 0), (Rgba8{255, 255, 255, 255}));
    }
    {
        const PreparedRenderer never_taken;  // made and destroyed without drawing
    }
    context_->make_current();  // the fixture's context, for the tests that follow
    const TriangleMesh sphere = shapes::icosphere(1.0, 1);
    const GpuMesh gpu(sphere);
    const Image img =
        render_to_image(*renderer_, {&gpu}, fit_camera(gpu.bounds(), 0, 0, 1), DrawStyle{}, 32, 32);
    EXPECT_EQ(img.at(0, 0), (Rgba8{255, 255, 255, 255}));
}

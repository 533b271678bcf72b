// SPDX-License-Identifier: MIT
// What mapping.perturbation relies on: a fully transparent mesh (alpha 0) neither shows nor
// occludes (the opaque pass discards it and the transparent pass writes no depth), so the
// displaced copy in MappingOutput::geometry is all that is seen, dents inside the input included.
#include <memory>

#include <gtest/gtest.h>

#include "meshdiff/geometry.h"
#include "meshdiff/mapping.h"
#include "meshdiff/registry.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/shapes.h"
#include "gl_fixture.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::render;

namespace {

TriangleMesh triangle(double z, double size)
{
    TriangleMesh m;
    m.positions = {{-size, -size, z}, {size, -size, z}, {0, size, z}};
    m.faces = {{0, 1, 2}};
    return m;
}

std::size_t differing_pixels(const Image& a, const Image& b)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        n += !(a.pixels()[i] == b.pixels()[i]);
    }
    return n;
}

//! The shared fixture under its own suite name.
class InvisibleMeshGl : public Gl
{
};

TEST_F(InvisibleMeshGl, FullyTransparentMeshNeitherShowsNorOccludes)
{
    // A large alpha-0 triangle in front of a small opaque one, listed first.
    const GpuMesh ghost(triangle(0.5, 2), std::vector<Rgba>(3, Rgba{0, 0, 1, 0}));
    const GpuMesh back(triangle(-0.5, 1), std::vector<Rgba>(3, Rgba{1, 0, 0, 1}));
    const int w = 96, h = 96;
    const Camera cam = fit_camera(box_union(ghost.bounds(), back.bounds()), 0, 0, 1);
    for (Shading shading :
         {Shading::Flat, Shading::Smooth, Shading::Wireframe, Shading::WireframeShaded}) {
        DrawStyle style;
        style.shading = shading;
        const Image both = render_to_image(*renderer_, {&ghost, &back}, cam, style, w, h);
        const Image alone = render_to_image(*renderer_, {&back}, cam, style, w, h);
        EXPECT_EQ(differing_pixels(both, alone), 0u) << static_cast<int>(shading);
    }
}

TEST_F(InvisibleMeshGl, PerturbationDentsShowThroughTheInvisibleInputMesh)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const ComponentInfo* info = reg.try_find(ComponentKind::Mapping, "perturbation");
    if (!info) {
        GTEST_SKIP() << "mapping.perturbation is not built";
    }
    // A constant negative field: every vertex dented inward by scale·diag, the whole displaced
    // sphere inside the input one.
    const TriangleMesh sphere = shapes::icosphere(1.0, 4);
    ScalarField field;
    field.name = "dent";
    field.kind = FieldKind::Signed;
    field.values.assign(sphere.n_vertices(), -1.0);
    const MappingOutput out =
        reg.mapping(*info).map({.mesh = sphere, .field = field}, Registry::params_for(*info, {}));
    const double shrunk = 1.0 - 0.05 * bounding_box(sphere).diagonal();
    EXPECT_NEAR(norm(out.geometry.positions[0]), shrunk, 1e-9);
    const GpuMesh input(sphere, out.colors);
    const GpuMesh displaced(out.geometry, out.geometry.colors);
    const int w = 128, h = 128;
    const Camera cam = fit_camera(input.bounds(), 0, 0, 1);
    const DrawStyle style;
    const Image both = render_to_image(*renderer_, {&input, &displaced}, cam, style, w, h);
    const Image alone = render_to_image(*renderer_, {&displaced}, cam, style, w, h);
    EXPECT_EQ(differing_pixels(both, alone), 0u);
    // The centre shows the grey surface; between the two silhouettes is background.
    const Rgba8 white{255, 255, 255, 255};
    EXPECT_FALSE(both.at(w / 2, h / 2) == white);
    const Vec3 between = project_ndc(cam, {0, 0.5 * (1 + shrunk), 0});
    const int row = static_cast<int>((1 - between.y) / 2 * h);
    EXPECT_TRUE(both.at(w / 2, row) == white) << row;
}

}  // namespace

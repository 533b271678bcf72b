// SPDX-License-Identifier: MIT
// libmeshdiff_render: camera, ticks, images and text on the CPU; then headless OpenGL pictures
// checked pixel by pixel against the colours that went in.
#include <cmath>
#include <memory>
#include <optional>

#include <gtest/gtest.h>

#include "meshdiff/mapping.h"
#include "meshdiff/registry.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/figures.h"
#include "meshdiff/render/font.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/shapes.h"
#include "gl_fixture.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::render;

namespace {

TriangleMesh triangle(double z = 0)
{
    TriangleMesh m;
    m.positions = {{-1, -1, z}, {1, -1, z}, {0, 1, z}};
    m.faces = {{0, 1, 2}};
    return m;
}

void expect_near(Rgba8 got, Rgba8 want, int tol, const std::string& where)
{
    EXPECT_NEAR(got.r, want.r, tol) << where;
    EXPECT_NEAR(got.g, want.g, tol) << where;
    EXPECT_NEAR(got.b, want.b, tol) << where;
}

// Pixel (column, row) of a world point, row 0 at the top as in Image.
std::pair<int, int> pixel_of(const Camera& cam, const Vec3& p, int w, int h)
{
    const Vec3 n = project_ndc(cam, p);
    return {static_cast<int>(std::floor((n.x + 1) / 2 * w)),
            static_cast<int>(std::floor((1 - n.y) / 2 * h))};
}

TEST(Camera, FitKeepsEveryCornerOfTheBoxInView)
{
    const Aabb box{{-3, 0, 1}, {5, 2, 9}};
    for (double az : {0.0, 37.0, 90.0, 200.0}) {
        for (double el : {-90.0, -30.0, 0.0, 45.0, 90.0}) {
            for (double aspect : {0.5, 1.0, 2.0}) {
                const Camera cam = fit_camera(box, az, el, aspect);
                for (int c = 0; c < 8; ++c) {
                    const Vec3 p{c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y,
                                 c & 4 ? box.max.z : box.min.z};
                    const Vec3 n = project_ndc(cam, p);
                    EXPECT_LT(std::abs(n.x), 1.0) << az << " " << el << " " << aspect;
                    EXPECT_LT(std::abs(n.y), 1.0) << az << " " << el << " " << aspect;
                    EXPECT_LT(std::abs(n.z), 1.0) << az << " " << el << " " << aspect;
                }
                // The target (box centre) is at the centre of the picture.
                const Vec3 centre = project_ndc(cam, 0.5 * (box.min + box.max));
                EXPECT_NEAR(centre.x, 0, 1e-5);
                EXPECT_NEAR(centre.y, 0, 1e-5);
            }
        }
    }
}

TEST(Camera, FitToTheMeshesFillsThePictureAndKeepsEveryVertexInside)
{
    // A sphere seen obliquely: its box's corners stick out far beyond its silhouette, so the
    // box fit leaves the sphere small; the vertex fit makes it fill the picture's height.
    const TriangleMesh sphere = shapes::icosphere(1.0, 4);
    for (double el : {0.0, 20.0, 45.0}) {
        const Camera by_box = fit_camera(bounding_box(sphere), 30, el, 1.5);
        const Camera by_mesh = fit_camera({&sphere}, 30, el, 1.5);
        double box_y = 0, mesh_y = 0;
        for (const Vec3& p : sphere.positions) {
            const Vec3 n = project_ndc(by_mesh, p);
            ASSERT_LT(std::abs(n.x), 1.0);
            ASSERT_LT(std::abs(n.y), 1.0);
            ASSERT_LT(std::abs(n.z), 1.0);
            mesh_y = std::max(mesh_y, std::abs(n.y));
            box_y = std::max(box_y, std::abs(project_ndc(by_box, p).y));
        }
        EXPECT_GT(mesh_y, 0.9) << el;          // within the 5 % margin of the frame
        EXPECT_GT(mesh_y, 1.2 * box_y) << el;  // and clearly larger than the box fit
    }
}

TEST(Camera, AzimuthAndElevationPlaceTheEye)
{
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    const Camera front = fit_camera(box, 0, 0, 1);
    EXPECT_NEAR(front.eye.x, 0, 1e-12);
    EXPECT_NEAR(front.eye.y, 0, 1e-12);
    EXPECT_GT(front.eye.z, std::sqrt(3.0));
    const Camera side = fit_camera(box, 90, 0, 1);
    EXPECT_GT(side.eye.x, std::sqrt(3.0));
    EXPECT_NEAR(side.eye.z, 0, 1e-12);
    const Camera top = fit_camera(box, 0, 90, 1);
    EXPECT_GT(top.eye.y, std::sqrt(3.0));
    // From the front, world +x is to the right and +y up.
    EXPECT_GT(project_ndc(front, {1, 0, 0}).x, 0);
    EXPECT_GT(project_ndc(front, {0, 1, 0}).y, 0);
    EXPECT_THROW(fit_camera(box, 0, 0, 0), InvalidInputError);
}

TEST(Camera, UnionHoldsBothBoxes)
{
    const Aabb u = box_union({{0, 0, 0}, {1, 1, 1}}, {{-2, 0.5, 0}, {0.5, 3, 0.5}});
    EXPECT_EQ(u.min, (Vec3{-2, 0, 0}));
    EXPECT_EQ(u.max, (Vec3{1, 3, 1}));
}

TEST(Figures, NiceTicksAreRoundAndInsideTheRange)
{
    const auto t = nice_ticks(0, 1, 5);
    ASSERT_EQ(t.size(), 6u);
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_NEAR(t[i].value, 0.2 * double(i), 1e-12);
    }
    EXPECT_EQ(t.front().label, "0");
    EXPECT_EQ(t.back().label, "1");
    for (auto [lo, hi] : {std::pair{-0.0037, 0.0123}, {3.0, 1234.5}, {-5.0, -4.999}}) {
        const auto ticks = nice_ticks(lo, hi, 6);
        ASSERT_GE(ticks.size(), 2u) << lo << " " << hi;
        const double step = ticks[1].value - ticks[0].value;
        const double mag = std::pow(10.0, std::floor(std::log10(step)));
        const double m = step / mag;
        EXPECT_TRUE(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6)
            << step;
        for (const auto& k : ticks) {
            EXPECT_GE(k.value, lo - 1e-12);
            EXPECT_LE(k.value, hi + 1e-12);
        }
    }
    EXPECT_EQ(nice_ticks(2, 2).size(), 1u);
    EXPECT_TRUE(nice_ticks(0, INFINITY).empty());
}

TEST(Figures, RampColourInterpolatesAndClamps)
{
    const std::vector<Rgba> ramp = {{0, 0, 1, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}};
    const MapRange r{10, 20};
    EXPECT_EQ(ramp_color(ramp, r, 10), ramp[0]);
    EXPECT_EQ(ramp_color(ramp, r, 15), ramp[1]);
    EXPECT_EQ(ramp_color(ramp, r, 20), ramp[2]);
    EXPECT_EQ(ramp_color(ramp, r, 99), ramp[2]);
    EXPECT_EQ(ramp_color(ramp, r, -99), ramp[0]);
    const Rgba q = ramp_color(ramp, r, 12.5);
    EXPECT_FLOAT_EQ(q.b, 0.5f);
    EXPECT_FLOAT_EQ(q.g, 0.5f);
}

TEST(Figures, ClippedEndsGetATriangleCapInTheEndColour)
{
    const Font& font = Font::default_font();
    ColorBar bar{"x", {0, 1}, {{0, 0, 1, 1}, {1, 0, 0, 1}}, {}, {}};
    const Image plain = draw_color_bar(font, bar, 300);
    bar.clipped_high = 3;
    const Image capped = draw_color_bar(font, bar, 300);
    // Layout at scale 1: pad 10, bar 22 wide, the ramp from row 42 (after the title); a cap
    // takes its first 22 rows. Its middle column there is red (the top colour) and white
    // beside it; without a cap that row is the ramp's own top colour across the bar.
    const Rgba8 tip = capped.at(21, 56), beside = capped.at(11, 44);
    EXPECT_GT(tip.r, 200);
    EXPECT_LT(tip.b, 60);
    EXPECT_GT(beside.g, 200);  // white: outside the triangle near its point
    EXPECT_GT(plain.at(11, 44).r, 200);
    EXPECT_LT(plain.at(11, 44).g, 60);
    bar.clipped_high = 0;
    bar.clipped_low = 2;
    const Image low = draw_color_bar(font, bar, 300);
    EXPECT_NE(low.at(21, 200).b, 0);  // still the ramp in the middle
    // The bottom cap: the ramp ends 22 rows higher (row 254 of a 300-row bar, legend-less), and
    // the rows below it hold the triangle in the bottom colour (blue).
    const Rgba8 bottom_tip = low.at(21, 262);
    EXPECT_GT(bottom_tip.b, 200);
    EXPECT_LT(bottom_tip.r, 60);
    EXPECT_GT(low.at(11, 272).g, 200);  // white beside the point
}

TEST(Image, PngRoundTripKeepsEveryPixel)
{
    Image img(7, 5, {10, 20, 30, 255});
    img.fill_rect(2, 1, 3, 2, {200, 100, 0, 255});
    img.set(6, 4, {1, 2, 3, 4});
    const Image back = Image::decode(img.encode_png(), "mem");
    ASSERT_EQ(back.width(), 7);
    ASSERT_EQ(back.height(), 5);
    EXPECT_EQ(back.pixels(), img.pixels());
    EXPECT_THROW(Image::decode("not a png", "x.png"), IOError);
}

TEST(Image, BlendIsStraightAlphaOver)
{
    Image img(1, 1, {0, 0, 255, 255});
    img.blend(0, 0, {255, 0, 0, 255}, 0.25f);
    EXPECT_EQ(img.at(0, 0), (Rgba8{64, 0, 191, 255}));
}

TEST(Image, LineCoversItsPixelsOnly)
{
    Image img(20, 20, {255, 255, 255, 255});
    img.line(2, 10.5, 18, 10.5, {0, 0, 0, 255}, 1.0);
    EXPECT_EQ(img.at(10, 10), (Rgba8{0, 0, 0, 255}));
    EXPECT_EQ(img.at(10, 5), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(img.at(0, 10), (Rgba8{255, 255, 255, 255}));
}

TEST(Font, TextStaysInsideItsBox)
{
    const Font& font = Font::default_font();
    Image img(200, 40, {255, 255, 255, 255});
    const double w = font.text_width("BASE: cow.off", 16);
    EXPECT_GT(w, 60);
    EXPECT_LT(w, 160);
    font.draw(img, "BASE: cow.off", 10, 25, 16, {0, 0, 0, 255});
    int inked = 0;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            if (img.at(x, y).r < 128) {
                ++inked;
                EXPECT_GE(x, 9);
                EXPECT_LE(x, 10 + w + 1);
                EXPECT_LE(y, 25 + 5);  // descenders stay within a third of the height
                EXPECT_GE(y, 25 - font.ascent(16) - 1);
            }
        }
    }
    EXPECT_GT(inked, 50);
    EXPECT_EQ(decode_utf8("a\xc2\xb1\xe2\x89\xa4"), (std::vector<char32_t>{'a', 0xB1, 0x2264}));
    EXPECT_THROW(Font("/nonexistent/font.ttf"), IOError);
}

// Every OpenGL test shares one context; without EGL they skip with its error.

TEST_F(Gl, ContextIsOpenGl33Core)
{
    EXPECT_FALSE(context_->description().empty());
    std::cout << "renderer: " << context_->description() << "\n";
}

TEST_F(Gl, FlatTriangleHasItsColourAtTheCentreAndBackgroundOutside)
{
    const TriangleMesh tri = triangle();
    const Rgba c{0.2f, 0.6f, 0.9f, 1};
    const GpuMesh gpu(tri, std::vector<Rgba>(3, c));
    const int w = 160, h = 120;
    const Camera cam = fit_camera(gpu.bounds(), 0, 0, double(w) / h);
    DrawStyle style;
    style.shading = Shading::Flat;
    style.background = {1, 1, 1, 1};
    // The headlight is straight on (n·l = 1): lit colour = vertex colour.
    const Image img = render_to_image(*renderer_, {&gpu}, cam, style, w, h);
    ASSERT_EQ(img.width(), w);
    ASSERT_EQ(img.height(), h);
    expect_near(img.at(w / 2, h / 2), to_rgba8(c), 1, "centre");
    const auto [cx, cy] = pixel_of(cam, {0, -1.0 / 3, 0}, w, h);
    expect_near(img.at(cx, cy), to_rgba8(c), 1, "centroid");
    for (auto [x, y] : {std::pair{0, 0}, {w - 1, 0}, {2, h - 1}, {w - 3, h - 1}}) {
        expect_near(img.at(x, y), {255, 255, 255, 255}, 0, "background");
    }
    // Turned 60° away, the diffuse term falls to cos 60° = 0.5: 0.4 + 0.6·0.5 = 0.7.
    const Camera oblique = fit_camera(gpu.bounds(), 60, 0, double(w) / h);
    const Image dim = render_to_image(*renderer_, {&gpu}, oblique, style, w, h);
    expect_near(dim.at(w / 2, h / 2), to_rgba8({0.2f * 0.7f, 0.6f * 0.7f, 0.9f * 0.7f, 1}), 2,
                "lit at 60 degrees");
}

TEST_F(Gl, WireframeDrawsEdgesAndLeavesTheInteriorEmpty)
{
    const GpuMesh gpu(triangle(), std::vector<Rgba>(3, Rgba{1, 0, 0, 1}));
    const int w = 200, h = 200;
    const Camera cam = fit_camera(gpu.bounds(), 0, 0, 1);
    DrawStyle style;
    style.shading = Shading::Wireframe;
    style.wire_width = 3;
    const Image img = render_to_image(*renderer_, {&gpu}, cam, style, w, h);
    expect_near(img.at(w / 2, h / 2), {255, 255, 255, 255}, 0, "interior");
    const Vec3 bottom = project_ndc(cam, {0, -1, 0});
    const double row = (1 - bottom.y) / 2 * h;
    expect_near(img.at(w / 2, static_cast<int>(std::lround(row)) - 2), {255, 0, 0, 255}, 2,
                "bottom edge");
    style.shading = Shading::WireframeShaded;
    const Image both = render_to_image(*renderer_, {&gpu}, cam, style, w, h);
    expect_near(both.at(w / 2, h / 2), {255, 0, 0, 255}, 1, "shaded interior");
    expect_near(both.at(w / 2, static_cast<int>(std::lround(row)) - 2), to_rgba8(style.wire_color),
                2, "dark edge");
}

TEST_F(Gl, TransparentInFrontBlendsOverOpaqueBehind)
{
    // Listed first, drawn second: opaque fragments go first whatever the order.
    const GpuMesh front(triangle(0.5), std::vector<Rgba>(3, Rgba{0, 0, 1, 0.5f}));
    const GpuMesh back(triangle(-0.5), std::vector<Rgba>(3, Rgba{1, 0, 0, 1}));
    const int w = 120, h = 120;
    const Camera cam = fit_camera(box_union(front.bounds(), back.bounds()), 0, 0, 1);
    DrawStyle style;
    style.lighting = false;
    const Image img = render_to_image(*renderer_, {&front, &back}, cam, style, w, h);
    expect_near(img.at(w / 2, h / 2), {128, 0, 128, 255}, 2, "0.5 blue over red");
}

TEST_F(Gl, RecolouringKeepsTheGeometry)
{
    const TriangleMesh tri = triangle();
    GpuMesh gpu(tri, std::vector<Rgba>(3, Rgba{1, 0, 0, 1}));
    const Camera cam = fit_camera(gpu.bounds(), 0, 0, 1);
    DrawStyle style;
    const Image red = render_to_image(*renderer_, {&gpu}, cam, style, 64, 64);
    gpu.set_colors(std::vector<Rgba>(3, Rgba{0, 1, 0, 1}));
    const Image green = render_to_image(*renderer_, {&gpu}, cam, style, 64, 64);
    expect_near(red.at(32, 32), {255, 0, 0, 255}, 1, "before");
    expect_near(green.at(32, 32), {0, 255, 0, 255}, 1, "after");
    // Same coverage: every pixel that is background in one is background in the other.
    for (std::size_t i = 0; i < red.pixels().size(); ++i) {
        const Rgba8 white{255, 255, 255, 255};
        EXPECT_EQ(red.pixels()[i] == white, green.pixels()[i] == white) << i;
    }
    EXPECT_THROW(gpu.set_colors(std::vector<Rgba>(2)), InvalidInputError);
}

// A field that is 0 on the left half of a plane and 1 on the right shows the two end colours.
void expect_halves(const MeshRenderer& renderer, const TriangleMesh& plane,
                   const std::vector<Rgba>& colors, Rgba left, Rgba right)
{
    const GpuMesh gpu(plane, colors);
    const int w = 200, h = 200;
    const Camera cam = fit_camera(gpu.bounds(), 0, 0, 1);
    const Image img = render_to_image(renderer, {&gpu}, cam, DrawStyle{}, w, h);
    for (double y : {0.2, 0.5, 0.8}) {
        const auto [lx, ly] = pixel_of(cam, {0.2, y, 0}, w, h);
        const auto [rx, ry] = pixel_of(cam, {0.8, y, 0}, w, h);
        expect_near(img.at(lx, ly), to_rgba8(left), 1, "left half");
        expect_near(img.at(rx, ry), to_rgba8(right), 1, "right half");
    }
}

std::vector<double> half_field(const TriangleMesh& plane)
{
    std::vector<double> f(plane.n_vertices());
    for (std::size_t i = 0; i < f.size(); ++i) {
        f[i] = plane.positions[i].x <= 0.5 ? 0.0 : 1.0;
    }
    return f;
}

TEST_F(Gl, HalfFieldGivesTwoColoursSetDirectly)
{
    const TriangleMesh plane = shapes::plane_grid(20, 20, 1.0);
    const Rgba blue{0, 0, 1, 1}, red{1, 0, 0, 1};
    std::vector<Rgba> colors;
    for (double v : half_field(plane)) {
        colors.push_back(v == 0 ? blue : red);
    }
    expect_halves(*renderer_, plane, colors, blue, red);
}

TEST_F(Gl, HalfFieldGivesTheEndColoursOfTheRainbow)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const ComponentInfo* info = reg.try_find(ComponentKind::Mapping, "rainbow");
    if (!info) {
        GTEST_SKIP() << "mapping.rainbow is not built";
    }
    const TriangleMesh plane = shapes::plane_grid(20, 20, 1.0);
    ScalarField field;
    field.name = "half";
    field.values = half_field(plane);
    const MappingOutput out =
        reg.mapping(*info).map({.mesh = plane, .field = field}, Registry::params_for(*info, {}));
    ASSERT_EQ(out.colors.size(), plane.n_vertices());
    ASSERT_GE(out.ramp.size(), 2u);
    EXPECT_EQ(out.range.lo, 0);
    EXPECT_EQ(out.range.hi, 1);
    EXPECT_NE(to_rgba8(out.ramp.front()), to_rgba8(out.ramp.back()));
    expect_halves(*renderer_, plane, out.colors, out.ramp.front(), out.ramp.back());
}

}  // namespace

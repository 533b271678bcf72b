// SPDX-License-Identifier: MIT
// `meshdiff compare --images` and `meshdiff render`: every file written, PNGs that decode at the
// expected size, histogram counts equal to the report's, a well-formed colour bar SVG with its
// tick values, and the overflow count in the legend.
#include "meshdiff/engine/compare_images.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "meshdiff/render/headless_context.h"
#include "meshdiff/shapes.h"
#include "meshdiff/engine/render_picture.h"
#include "meshdiff/engine/study_images.h"
#include "cli_run.h"
#include "test_support.h"

using namespace meshdiff;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

//! The figures' settings of these tests: a fresh folder, small panels.
engine::ImageSettings small_images()
{
    engine::ImageSettings s;
    s.dir = test::temp_dir();
    s.panel_width = 160;
    s.panel_height = 120;
    return s;
}

//! A hand-made result on two plane grids of n × n and m × m cells, fields to be added.
engine::CompareOutput plane_result(int n, int m)
{
    engine::CompareOutput r;
    r.base = std::make_shared<const TriangleMesh>(shapes::plane_grid(n, n, 1.0));
    r.other = shapes::plane_grid(m, m, 1.0);
    return r;
}

// Skips when there is no headless OpenGL here (CI without Mesa's EGL); says why.
#define MESHDIFF_REQUIRE_GL()                               \
    try {                                                   \
        const render::HeadlessContext probe_;               \
    } catch (const render::GraphicsError& e) {              \
        GTEST_SKIP() << "no headless OpenGL: " << e.what(); \
    }

render::Image png(const fs::path& p)
{
    return render::Image::decode(test::read_bytes(p), p.string());
}

std::vector<std::size_t> csv_counts(const std::string& csv)
{
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "bin,lower,upper,count");
    std::vector<std::size_t> counts;
    while (std::getline(in, line)) {
        counts.push_back(std::stoull(line.substr(line.rfind(',') + 1)));
    }
    return counts;
}

// Tag balance of the SVG (every element closed in order), enough to catch broken markup.
bool well_formed(const std::string& xml, std::string& why)
{
    std::vector<std::string> stack;
    for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1)) {
        const std::size_t end = xml.find('>', i);
        if (end == std::string::npos) {
            why = "unterminated tag at " + std::to_string(i);
            return false;
        }
        const std::string tag = xml.substr(i + 1, end - i - 1);
        if (tag.empty() || tag[0] == '?' || tag[0] == '!') {
            continue;
        }
        if (tag.find('<') != std::string::npos) {
            why = "'<' inside a tag at " + std::to_string(i);
            return false;
        }
        if (tag[0] == '/') {
            if (stack.empty() || stack.back() != tag.substr(1)) {
                why =
                    "</" + tag.substr(1) + "> closes " + (stack.empty() ? "nothing" : stack.back());
                return false;
            }
            stack.pop_back();
        } else if (tag.back() != '/') {
            stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
        }
    }
    why = stack.empty() ? "" : "<" + stack.back() + "> is never closed";
    return stack.empty() && xml.find("<svg") != std::string::npos;
}

const char* const per_field_files[] = {"_triptych.png", "_colorbar.png", "_colorbar.svg",
                                       "_histogram.png", "_histogram.csv"};

TEST(CompareImages, WritesEveryFigureWithCountsOfTheReport)
{
    MESHDIFF_REQUIRE_GL();
    const fs::path dir = test::temp_dir();
    const test::CliRun r = test::run_cli(
        {"compare", "gen:icosphere?subdivisions=3", "gen:icosphere?subdivisions=1&radius=1.02",
         "--metrics", "distance,mean_curvature", "--report", (dir / "r.json").string(), "--csv",
         (dir / "r.csv").string(), "--images", (dir / "img").string(), "--size", "200x160",
         "--bins", "16", "--image-fields", "all", "--animation"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = json::parse(test::read_bytes(dir / "r.json"));
    // Every CSV column but vertex,x,y,z is a per-vertex field and gets its five files.
    std::string header = test::read_bytes(dir / "r.csv");
    header = header.substr(0, header.find('\n'));
    std::vector<std::string> fields;
    std::istringstream cols(header);
    for (std::string c; std::getline(cols, c, ',');) {
        fields.push_back(c);
    }
    fields.erase(fields.begin(), fields.begin() + 4);
    ASSERT_GE(fields.size(), 4u);
    for (const auto& f : fields) {
        if (f.size() > 6 && f.substr(f.size() - 6) == "_flags") {
            // A flag field is drawn by category: triptych and legend, no histogram.
            EXPECT_TRUE(fs::exists(dir / "img" / (f + "_triptych.png"))) << f;
            EXPECT_TRUE(fs::exists(dir / "img" / (f + "_colorbar.svg"))) << f;
            EXPECT_FALSE(fs::exists(dir / "img" / (f + "_histogram.png"))) << f;
            continue;
        }
        for (const char* suffix : per_field_files) {
            EXPECT_TRUE(fs::exists(dir / "img" / (f + suffix))) << f << suffix;
        }
        const render::Image hist = png(dir / "img" / (f + "_histogram.png"));
        EXPECT_EQ(hist.width(), 800);
        EXPECT_EQ(hist.height(), 450);
        const render::Image tri = png(dir / "img" / (f + "_triptych.png"));
        EXPECT_GT(tri.width(), 3 * 200) << f;
        EXPECT_GT(tri.height(), 160) << f;
        const render::Image bar = png(dir / "img" / (f + "_colorbar.png"));
        EXPECT_GE(bar.height(), 480) << f;
    }
    const render::Image sbs = png(dir / "img" / "side_by_side.png");
    EXPECT_GT(sbs.width(), 2 * 200);
    EXPECT_LT(sbs.width(), 3 * 200);
    EXPECT_TRUE(fs::exists(dir / "img" / "overlay.png"));
    EXPECT_TRUE(fs::exists(dir / "img" / "distance_animation.png"));

    // Same bins, same counts as the report's Stats histogram.
    const auto counts = csv_counts(test::read_bytes(dir / "img" / "distance_histogram.csv"));
    const auto& h = report["metrics"]["distance"]["field"]["histogram"];
    EXPECT_EQ(counts.size(), 16u);
    EXPECT_EQ(json(counts), h["counts"]);
    const auto mc =
        csv_counts(test::read_bytes(dir / "img" / "mean_curvature_difference_histogram.csv"));
    EXPECT_EQ(json(mc), report["metrics"]["mean_curvature"]["difference"]["histogram"]["counts"]);

    // The SVG bar is well-formed and shows the ticks of its range (rainbow, range=data: the
    // field's min..max).
    const std::string svg = test::read_bytes(dir / "img" / "distance_colorbar.svg");
    std::string why;
    EXPECT_TRUE(well_formed(svg, why)) << why;
    const auto& stats = report["metrics"]["distance"]["field"];
    const auto ticks =
        render::nice_ticks(stats["min"].get<double>(), stats["max"].get<double>(), 6);
    ASSERT_GE(ticks.size(), 2u);
    for (const auto& t : ticks) {
        EXPECT_NE(svg.find(">" + t.label + "</text>"), std::string::npos) << t.label;
    }
}

TEST(CompareImages, OverflowIsLeftOutOfTheRangeAndCountedInTheLegend)
{
    MESHDIFF_REQUIRE_GL();
    Registry reg;
    reg.load_directory(test::plugin_dir());
    engine::CompareOutput result = plane_result(8, 4);
    ScalarField f;
    f.name = "mean_curvature_difference";
    f.unit = "1/length";
    for (std::size_t i = 0; i < result.base->n_vertices(); ++i) {
        f.values.push_back(double(i % 7));
    }
    f.values[3] = 1e40;  // the paper's Table 1: a curvature that went to "infinity"
    f.values[5] = std::numeric_limits<double>::infinity();
    result.vertex_fields.push_back(f);
    engine::ImageSettings s = small_images();
    s.animation = true;
    const auto files = engine::write_images(reg, result, s);
    // The field's five, side by side, overlay, the animation strip, and 12 + 12 numbered frames
    // (reveal, then blend along the comparison pairs).
    EXPECT_EQ(files.size(), 5u + 3u + 24u);
    for (const char* frame : {"animation/mean_curvature_difference_reveal_0001.png",
                              "animation/mean_curvature_difference_reveal_0012.png",
                              "animation/mean_curvature_difference_blend_0012.png"}) {
        EXPECT_TRUE(fs::exists(s.dir / frame)) << frame;
    }
    const std::string svg = test::read_bytes(s.dir / "mean_curvature_difference_colorbar.svg");
    EXPECT_NE(svg.find("overflow"), std::string::npos);
    EXPECT_NE(svg.find("1 vertex"), std::string::npos);
    // The range is that of the finite, non-overflowed values: 0..6.
    const MappingOutput mapped =
        engine::apply_mapping(reg, engine::choose_mapping(reg, "", FieldKind::Magnitude), {},
                              {.mesh = *result.base, .field = f});
    EXPECT_EQ(mapped.range.lo, 0);
    EXPECT_EQ(mapped.range.hi, 6);
    EXPECT_NE(svg.find(">6</text>"), std::string::npos);
    // The histogram counts every value but the two left out.
    std::size_t total = 0;
    for (auto c : csv_counts(test::read_bytes(s.dir / "mean_curvature_difference_histogram.csv"))) {
        total += c;
    }
    EXPECT_EQ(total, result.base->n_vertices() - 2);
}

TEST(CompareImages, ByDefaultOnlyEachMetricsMainFieldsAndNoAnimation)
{
    MESHDIFF_REQUIRE_GL();
    const fs::path dir = test::temp_dir();
    const std::vector<std::string> run = {
        "compare",   "gen:icosphere?subdivisions=3", "gen:icosphere?subdivisions=1&radius=1.02",
        "--metrics", "distance,gaussian_curvature",  "--size",
        "160x120"};
    auto with = [&](std::vector<std::string> extra, const fs::path& out) {
        std::vector<std::string> args = run;
        args.push_back("--images");
        args.push_back(out.string());
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_cli(args);
    };
    ASSERT_EQ(with({}, dir / "a").status, 0);
    // The declared figures: distance, signed_distance, gaussian_curvature_difference.
    for (const char* f : {"distance", "signed_distance", "gaussian_curvature_difference"}) {
        EXPECT_TRUE(fs::exists(dir / "a" / (std::string(f) + "_triptych.png"))) << f;
    }
    EXPECT_FALSE(fs::exists(dir / "a" / "gaussian_curvature_base_triptych.png"));
    EXPECT_FALSE(fs::exists(dir / "a" / "distance_animation.png"));
    EXPECT_FALSE(fs::exists(dir / "a" / "animation"));
    EXPECT_TRUE(fs::exists(dir / "a" / "side_by_side.png"));
    // --image-fields picks others; a name the run lacks is an error naming what it has.
    ASSERT_EQ(with({"--image-fields", "gaussian_curvature_base"}, dir / "b").status, 0);
    EXPECT_TRUE(fs::exists(dir / "b" / "gaussian_curvature_base_triptych.png"));
    EXPECT_FALSE(fs::exists(dir / "b" / "distance_triptych.png"));
    const auto bad = with({"--image-fields", "nope"}, dir / "c");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("--image-fields: no per-vertex field 'nope' (has: distance"),
              std::string::npos)
        << bad.err;
    EXPECT_EQ(test::run_cli({"compare", "gen:cube", "gen:cube", "--animation"}).status, 2);
}

TEST(CompareImages, CurvatureTriptychsColourEachMeshWithItsOwnCurvature)
{
    // Spheres of radius 1 (BASE) and 2 (OTHER): OTHER's own Gaussian curvature is 1/4 at every
    // vertex, what the left panel of the paper's Figures 8-10 shows.
    Registry reg;
    reg.load_directory(test::plugin_dir());
    engine::CompareSettings cs;
    cs.base = "gen:icosphere?subdivisions=3";
    cs.other = "gen:icosphere?subdivisions=3&radius=2";
    cs.metrics = {"gaussian_curvature"};
    cs.keep_fields = true;
    cs.keep_other = true;
    const engine::CompareOutput r = engine::run_compare(reg, cs, Progress::none());
    std::string key;
    const std::vector<double> own =
        engine::own_field_of_other(reg, r, "gaussian_curvature_difference", key);
    EXPECT_EQ(key, "gaussian_curvature");
    ASSERT_EQ(own.size(), r.other.n_vertices());
    double mean = 0;
    for (const double k : own) mean += k / double(own.size());
    EXPECT_NEAR(mean, 0.25, 0.25 * 0.02);
    EXPECT_TRUE(engine::own_field_of_other(reg, r, "distance", key).empty());
    MESHDIFF_REQUIRE_GL();
    engine::ImageSettings s = small_images();
    engine::write_images(reg, r, s);
    // OTHER, BASE (each in its own curvature), their shared bar, the difference and its bar.
    const render::Image tri = png(s.dir / "gaussian_curvature_difference_triptych.png");
    EXPECT_GT(tri.width(), 3 * 160 + 2 * 60);
}

TEST(CompareImages, OneOutlierNoLongerSetsTheRangeAndTheClippedEndIsMarked)
{
    MESHDIFF_REQUIRE_GL();
    Registry reg;
    reg.load_directory(test::plugin_dir());
    engine::CompareOutput result = plane_result(10, 4);
    ScalarField f;
    f.name = "gaussian_curvature_difference";
    f.unit = "1/length^2";
    for (std::size_t i = 0; i < result.base->n_vertices(); ++i) {
        f.values.push_back(double(i % 10) / 10);  // 0 .. 0.9
    }
    f.values[17] = 1.5e9;  // one sliver (the demo's strip was uniformly blue)
    result.vertex_fields.push_back(f);
    engine::ImageSettings s = small_images();
    engine::write_images(reg, result, s);
    const std::string svg = test::read_bytes(s.dir / "gaussian_curvature_difference_colorbar.svg");
    // clip:99 of the pooled values: up to 0.9, the sliver drawn in the top colour, a cap and a
    // count on the bar.
    EXPECT_NE(svg.find(">0.8</text>"), std::string::npos) << svg;
    EXPECT_EQ(svg.find("1e+09"), std::string::npos) << svg;
    EXPECT_NE(svg.find("<polygon"), std::string::npos) << svg;
    EXPECT_NE(svg.find("1 vertex above 0.9 (top cap)"), std::string::npos) << svg;
    // The paper's dynamic scaling is one setting away: the mapping's own range.
    engine::ImageSettings d = s;
    d.dir = test::temp_dir();
    d.overrides["rainbow.range"] = "data";
    engine::write_images(reg, result, d);
    const std::string full = test::read_bytes(d.dir / "gaussian_curvature_difference_colorbar.svg");
    EXPECT_NE(full.find("1.5e+09"), std::string::npos) << full;
    EXPECT_EQ(full.find("<polygon"), std::string::npos);
}

TEST(CompareImages, FlagFieldsAreDrawnByCategoryWithALegend)
{
    MESHDIFF_REQUIRE_GL();
    Registry reg;
    reg.load_directory(test::plugin_dir());
    engine::CompareOutput result = plane_result(6, 3);
    ScalarField f;
    f.name = "mean_curvature_flags";
    f.kind = FieldKind::Flags;
    f.categories = {"boundary", "non-manifold", "degenerate", "unreferenced"};
    f.values.assign(result.base->n_vertices(), 0.0);
    f.values[0] = 1;      // boundary
    f.values[1] = 1 + 2;  // boundary and non-manifold: drawn as the rarer, non-manifold
    f.values[2] = 1;
    result.vertex_fields.push_back(f);
    engine::ImageSettings s = small_images();
    engine::write_images(reg, result, s);
    EXPECT_TRUE(fs::exists(s.dir / "mean_curvature_flags_triptych.png"));
    EXPECT_FALSE(fs::exists(s.dir / "mean_curvature_flags_histogram.png"));  // no scale to bin
    const std::string svg = test::read_bytes(s.dir / "mean_curvature_flags_colorbar.svg");
    EXPECT_NE(svg.find("boundary: 3 vertices"), std::string::npos) << svg;
    EXPECT_NE(svg.find("non-manifold: 1 vertex"), std::string::npos) << svg;
    EXPECT_NE(svg.find("no flag: " + std::to_string(result.base->n_vertices() - 3) + " vertices"),
              std::string::npos)
        << svg;
    EXPECT_EQ(svg.find("<rect x=\"10\" y=\"") == std::string::npos, false);  // legend boxes
}

TEST(RenderCommand, FieldFromTheFieldsPlyWithColourBar)
{
    MESHDIFF_REQUIRE_GL();
    const fs::path dir = test::temp_dir();
    const std::string base = "gen:icosphere?subdivisions=2";
    test::CliRun r = test::run_cli({"compare", base, "gen:cube", "--metrics", "distance",
                                    "--fields", (dir / "f.ply").string(), "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = test::run_cli({"render", base, "--field", "distance", "--from", (dir / "f.ply").string(),
                       "--size", "320x240", "--view", "10,30", "-o", (dir / "d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const render::Image img = png(dir / "d.png");
    EXPECT_EQ(img.width(), 320);
    EXPECT_EQ(img.height(), 240);
    // The picture holds saturated colormap pixels (the field) and the white background.
    int coloured = 0;
    for (const auto& p : img.pixels()) {
        coloured += std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) > 100;
    }
    EXPECT_GT(coloured, 1000);
    EXPECT_EQ(img.at(0, 0), (render::Rgba8{255, 255, 255, 255}));

    r = test::run_cli({"render", base, "--shading", "wireframe", "-o", (dir / "w.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(png(dir / "w.png").width(), 1024);

    r = test::run_cli({"render", base, "--field", "nope", "--from", (dir / "f.ply").string(), "-o",
                       (dir / "x.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no vertex field 'nope' (has: distance"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(RenderCommand, BadOptionsAreUsageErrors)
{
    for (const auto& extra : std::vector<std::vector<std::string>>{{"--view", "30"},
                                                                   {"--view", "0,100"},
                                                                   {"--size", "10x10"},
                                                                   {"--size", "800"},
                                                                   {"--shading", "phong"}}) {
        std::vector<std::string> args = {"render", "gen:cube", "-o", "/nonexistent/x.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        const test::CliRun r = test::run_cli(args);
        EXPECT_EQ(r.status, 2) << extra[0] << " " << extra[1] << ": " << r.err;
    }
    EXPECT_EQ(engine::parse_view("-45.5,90"), (std::pair{-45.5, 90.0}));
    EXPECT_EQ(engine::parse_size("640x480"), (std::pair{640, 480}));
    EXPECT_EQ(test::run_cli({"render", "gen:cube"}).status, 2);  // no -o
}

TEST(RenderCommand, JpegIsJpegAndOtherExtensionsAreRefused)
{
    const fs::path dir = test::temp_dir();
    const std::string png = (dir / "t.png").string(), jpg = (dir / "t.JPG").string();
    ASSERT_EQ(test::run_cli({"render", "gen:torus", "-o", png, "--size", "160x120"}).status, 0);
    const auto r = test::run_cli({"render", "gen:torus", "-o", jpg, "--size", "160x120"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string bytes = test::read_bytes(jpg);
    ASSERT_GE(bytes.size(), 3u);
    EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0xFF);  // JPEG's SOI marker, not PNG's
    EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0xD8);
    // The same picture as the PNG, within JPEG's loss.
    const render::Image a = render::Image::decode(test::read_bytes(png), png);
    const render::Image b = render::Image::decode(bytes, jpg);
    ASSERT_EQ(a.width(), b.width());
    ASSERT_EQ(a.height(), b.height());
    double diff = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            diff += std::abs(int(a.at(x, y).g) - int(b.at(x, y).g));
        }
    }
    EXPECT_LT(diff / (a.width() * a.height()), 6.0);
    const auto bmp = test::run_cli({"render", "gen:torus", "-o", (dir / "t.bmp").string()});
    EXPECT_EQ(bmp.status, 2);
    EXPECT_NE(bmp.err.find(".png, .jpg or .jpeg"), std::string::npos) << bmp.err;
    EXPECT_FALSE(fs::exists(dir / "t.bmp"));
}

}  // namespace

TEST(StemNames, StudyFileNamesAreReadableAndNeverShared)
{
    engine::StemNames names;
    EXPECT_EQ(names("15% of the faces"), "15pct-of-the-faces");
    EXPECT_EQ(names("ratio 0.2"), "ratio-0-2");
    EXPECT_EQ(names("quadric"), "quadric");
    EXPECT_EQ(names("a/b"), "a-b");
    const std::string second = names("a-b");  // meets a/b: its own hash
    EXPECT_EQ(second.rfind("a-b-", 0), 0u) << second;
    EXPECT_EQ(second.size(), 10u);
    EXPECT_EQ(names("a/b"), "a-b");  // the same name keeps its part
    EXPECT_EQ(names("a-b"), second);
    EXPECT_EQ(names("%%%"), "pctpctpct");
    EXPECT_EQ(names("///"), "x");
    engine::StemNames again;  // the hash is the name's own: the same in every run
    (void)again("a/b");
    EXPECT_EQ(again("a-b"), second);
}

TEST(FileStem, NamesThatMeetWhenSanitisedStayApart)
{
    // Datasets `a/b` and `a_b` (methods `q/1` and `q_1`) wrote the same figure files.
    EXPECT_EQ(engine::file_stem("mean_curvature_difference"), "mean_curvature_difference");
    EXPECT_EQ(engine::file_stem("a_b"), "a_b");
    EXPECT_NE(engine::file_stem("a/b"), engine::file_stem("a_b"));
    EXPECT_NE(engine::file_stem("q/1"), engine::file_stem("q_1"));
    EXPECT_NE(engine::file_stem("a/b"), engine::file_stem("a:b"));
    EXPECT_EQ(engine::file_stem("a/b").rfind("a_b-", 0), 0u) << engine::file_stem("a/b");
    EXPECT_EQ(engine::file_stem("a/b").size(), 10u);  // the sanitised name, '-', 6 hex digits
    EXPECT_EQ(engine::file_stem("a/b"), engine::file_stem("a/b"));
}

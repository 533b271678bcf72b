// SPDX-License-Identifier: MIT
// The real window under xvfb-run: three views with colormap colours in the difference view and
// the ImGui panel; a missing file shows its error in the panel instead of ending the program.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "meshdiff/mesh_io.h"
#include "meshdiff/render/image.h"
#include "test_support.h"

namespace meshdiff::gui {
namespace {

namespace fs = std::filesystem;

struct GuiRun
{
    int rc = -1;
    std::string out;
};

//! Runs the GUI under xvfb-run with `args`, stdout and stderr captured.
GuiRun run_gui(const std::string& args)
{
    // LeakSanitizer (the CI's ASan build) would report the X and Mesa libraries' own
    // allocations at exit; the GUI's code is leak-checked by the library tests.
    const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 1280x800x24' '" +
                            std::string(MESHDIFF_TEST_GUI) + "' " + args + " --size 1280x800 2>&1";
    GuiRun r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) {
        return r;
    }
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe)) {
        r.out += buf;
    }
    const int status = pclose(pipe);
    r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

bool have_xvfb()
{
    return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

//! A colormap colour: saturated, not grey (chroma above 80 of 255).
bool saturated(render::Rgba8 p)
{
    const int hi = std::max({p.r, p.g, p.b}), lo = std::min({p.r, p.g, p.b});
    return hi - lo > 80;
}

//! Fraction of the pixels in [x0, x1) × [y0, y1) that satisfy `pred`.
template <class P>
double fraction(const render::Image& img, int x0, int y0, int x1, int y1, P pred)
{
    std::size_t n = 0, hit = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            ++n;
            hit += pred(img.at(x, y)) ? 1 : 0;
        }
    }
    return n ? double(hit) / double(n) : 0;
}

// The window layout of app.cpp at 1280×800: a 430-pixel panel, then three equal views.
constexpr int panel = 430, view_w = (1280 - panel) / 3;

TEST(GuiSmoke, ThreeViewsWithTheDistanceField)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    const fs::path shot = dir / "gui.png";
    std::string args =
        "'gen:sphere?slices=48&stacks=24' 'gen:icosphere?subdivisions=2' "
        "--metrics distance --save-views '";
    args += dir.string();
    args += "' --screenshot '";
    args += shot.string();
    args += "' --frames 4";
    const GuiRun r = run_gui(args);
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_EQ(r.out.find("error"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(shot)) << r.out;
    const render::Image img = render::Image::decode(test::read_bytes(shot), shot.string());
    ASSERT_EQ(img.width(), 1280);
    ASSERT_EQ(img.height(), 800);
    const int y0 = 40, y1 = 760;
    const double base = fraction(img, panel, y0, panel + view_w, y1, saturated);
    const double other = fraction(img, panel + view_w, y0, panel + 2 * view_w, y1, saturated);
    const double diff = fraction(img, panel + 2 * view_w, y0, 1280, y1, saturated);
    // The sphere fills a good part of each view; only the difference view is in colour.
    EXPECT_GT(diff, 0.10) << "difference view: " << diff;
    EXPECT_LT(base, 0.01) << "base view: " << base;
    EXPECT_LT(other, 0.01) << "other view: " << other;
    // Both grey views show a mesh (darker than the background somewhere in the middle).
    auto shaded = [](render::Rgba8 p) { return p.r < 225 && !saturated(p); };
    EXPECT_GT(fraction(img, panel, y0, panel + view_w, y1, shaded), 0.10);
    EXPECT_GT(fraction(img, panel + view_w, y0, panel + 2 * view_w, y1, shaded), 0.10);
    // The panel has text (dark pixels) and the colour bar (saturated pixels).
    auto dark = [](render::Rgba8 p) { return p.r < 90 && p.g < 90 && p.b < 90; };
    EXPECT_GT(fraction(img, 0, 0, panel, 800, dark), 0.005);
    EXPECT_GT(fraction(img, 0, 0, panel, 800, saturated), 0.01);
    // Each view saved on its own, at its size in the window.
    const auto view = render::Image::decode(test::read_bytes(dir / "view_difference.png"), "v");
    EXPECT_EQ(view.width(), 1280 - panel - 2 * view_w);
    EXPECT_GT(fraction(view, 0, 0, view.width(), view.height(), saturated), 0.10);
    const auto grey = render::Image::decode(test::read_bytes(dir / "view_base.png"), "b");
    EXPECT_LT(fraction(grey, 0, 0, grey.width(), grey.height(), saturated), 0.01);
}

TEST(GuiSmoke, AMissingFileIsShownNotFatal)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    const fs::path shot = dir / "error.png";
    const std::string missing = (dir / "no_such_mesh.off").string();
    const GuiRun r =
        run_gui("'" + missing + "' 'gen:sphere' --screenshot '" + shot.string() + "' --frames 3");
    // Shown in the window, and a scripted run that showed an error fails.
    ASSERT_EQ(r.rc, 1) << r.out;
    EXPECT_NE(r.out.find("meshdiff-gui: error: compare: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no_such_mesh.off"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(shot)) << r.out;
    const render::Image img = render::Image::decode(test::read_bytes(shot), shot.string());
    // The error line is drawn in red in the panel.
    auto red = [](render::Rgba8 p) { return p.r > 170 && p.g < 80 && p.b < 80; };
    EXPECT_GT(fraction(img, 0, 0, panel, 200, red), 0.002);
}

//! The report without its timings (the only part that differs between two runs).
std::string report_without_timings(const fs::path& path)
{
    auto j = nlohmann::json::parse(test::read_bytes(path));
    j.erase("timings_s");
    return j.dump();
}

TEST(GuiSmoke, ExportsAreTheClis)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    const std::string meshes =
        "'gen:sphere?slices=32&stacks=16' 'gen:icosphere?subdivisions=2' "
        "--metrics distance,gaussian_curvature";
    auto outputs = [&](const std::string& stem) {
        std::string a = " --report '";
        a += (dir / (stem + ".json")).string();
        a += "' --csv '";
        a += (dir / (stem + ".csv")).string();
        a += "' --fields '";
        a += (dir / (stem + ".ply")).string();
        a += "'";
        return a;
    };
    std::string gui_args = meshes;
    gui_args += outputs("g");
    gui_args += " --screenshot '";
    gui_args += (dir / "g.png").string();
    gui_args += "' --frames 2";
    const GuiRun r = run_gui(gui_args);
    ASSERT_EQ(r.rc, 0) << r.out;
    std::string cli = "'";
    cli += test::cli_path().string();
    cli += "' compare ";
    cli += meshes;
    cli += " --quiet";
    cli += outputs("c");
    ASSERT_EQ(std::system(cli.c_str()), 0) << cli;
    EXPECT_EQ(test::read_bytes(dir / "g.csv"), test::read_bytes(dir / "c.csv"));
    EXPECT_EQ(test::read_bytes(dir / "g.ply"), test::read_bytes(dir / "c.ply"));
    EXPECT_EQ(report_without_timings(dir / "g.json"), report_without_timings(dir / "c.json"));
}

TEST(GuiScript, BadOptionsAndOutputsStopBeforeAWindowOpens)
{
    // No display needed: these are refused before GLFW starts.
    const fs::path dir = test::temp_dir();
    auto gui = [&](const std::string& args) {
        const std::string cmd = "'" + std::string(MESHDIFF_TEST_GUI) + "' " + args + " 2>&1";
        GuiRun r;
        FILE* pipe = popen(cmd.c_str(), "r");
        char buf[4096];
        while (pipe && std::fgets(buf, sizeof buf, pipe)) {
            r.out += buf;
        }
        const int status = pipe ? pclose(pipe) : -1;
        r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return r;
    };
    GuiRun r = gui("gen:sphere gen:torus --layout sidebyside");
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("layout 'sidebyside'"), std::string::npos) << r.out;
    r = gui("gen:sphere gen:torus --shading glossy");
    EXPECT_EQ(r.rc, 2) << r.out;
    r = gui("gen:sphere gen:torus --log-level loud");
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("log level 'loud'"), std::string::npos) << r.out;
    const std::string base = (dir / "c.off").string();
    write_file_atomic(base, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    r = gui("'" + base + "' gen:sphere --report '" + base + "'");
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("--report"), std::string::npos) << r.out;
    EXPECT_EQ(test::read_bytes(base), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::string same = (dir / "r.json").string();
    r = gui("gen:sphere gen:torus --report '" + same + "' --csv '" + same + "'");
    EXPECT_EQ(r.rc, 2) << r.out;
    r = gui("gen:sphere gen:torus --report '" + (dir / "no" / "r.json").string() + "'");
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_FALSE(fs::exists(dir / "r.json"));
}

TEST(GuiScript, OrbitTurnsTheCameraAndPrintsTheFrameTimes)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    // A 160k-triangle BASE gets a proxy while the camera turns; the 320-triangle OTHER does not.
    const GuiRun r = run_gui(
        "'gen:sphere?slices=400&stacks=200' 'gen:icosphere?subdivisions=2' "
        "--metrics distance --orbit 6 --screenshot '" +
        (dir / "s.png").string() + "' --frames 2");
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto at = r.out.find("orbit 6 steps: ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(line.find("ms mean"), std::string::npos) << line;
    EXPECT_NE(line.find("full resolution at rest"), std::string::npos) << line;
    EXPECT_EQ(line.find("proxies of 0 and"), std::string::npos) << line;  // BASE had one
    EXPECT_NE(line.find(" and 0 triangles"), std::string::npos) << line;  // OTHER is small
    EXPECT_EQ(run_gui("gen:sphere gen:torus --orbit 0").rc, 2);
}

TEST(GuiScript, ExportsAppearTogetherOrNotAtAll)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    if (!fs::exists("/dev/full")) {
        GTEST_SKIP() << "no /dev/full on this machine";
    }
    const fs::path dir = test::temp_dir();
    const std::string meshes = "'gen:sphere?slices=16&stacks=8' 'gen:icosphere?subdivisions=1' ";
    // The CSV goes to a device that fails at the commit: neither the report nor the views appear.
    GuiRun r = run_gui(meshes + "--report '" + (dir / "r.json").string() +
                       "' --csv /dev/full --save-views '" + (dir / "views").string() +
                       "' --screenshot '" + (dir / "s.png").string() + "' --frames 2");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_NE(r.out.find("/dev/full"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "r.json"));
    EXPECT_FALSE(fs::exists(dir / "views" / "view_base.png"));
    // The same run to files: all appear, and --save-views makes its folder.
    r = run_gui(meshes + "--report '" + (dir / "r.json").string() + "' --csv '" +
                (dir / "r.csv").string() + "' --save-views '" + (dir / "views2").string() +
                "' --screenshot '" + (dir / "s.png").string() + "' --frames 2");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_TRUE(fs::exists(dir / "r.json"));
    EXPECT_TRUE(fs::exists(dir / "r.csv"));
    for (const char* v : {"view_base.png", "view_other.png", "view_difference.png"}) {
        EXPECT_TRUE(fs::exists(dir / "views2" / v)) << v;
    }
}

TEST(GuiSmoke, SimplifyThenInspectAVertex)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path shot = test::temp_dir() / "inspect.png";
    // (1050, 400) lies on the torus in the difference view at the default camera.
    const GuiRun r = run_gui(
        "gen:torus --simplify quadric:0.1 --metrics distance --inspect "
        "1050,400 --screenshot '" +
        shot.string() + "' --frames 2");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("simplifier.quadric: 2304 -> 230 faces"), std::string::npos) << r.out;
    // The inspector's comparison pair comes from its own closest-point query on OTHER; the
    // distance field at that vertex must be the same number.
    const auto at = r.out.find("inspect: BASE vertex ");
    ASSERT_NE(at, std::string::npos) << r.out;
    std::istringstream line(r.out.substr(at));
    std::string w;
    double pair = -1, field = -2;
    while (line >> w && w != "distance") {
    }
    line >> pair;
    while (line >> w && w != "distance") {
    }
    line >> field;
    EXPECT_GT(pair, 0);
    EXPECT_NEAR(pair, field, 1e-8 * (1 + pair)) << r.out;
}

TEST(GuiSmoke, ASavedSessionReopensTheSameComparison)
{
    if (!have_xvfb()) {
        GTEST_SKIP() << "xvfb-run is missing (scripts/setup installs it)";
    }
    const fs::path dir = test::temp_dir();
    std::string first =
        "'gen:sphere?slices=24&stacks=12' 'gen:icosphere?subdivisions=1' "
        "--metrics distance,hausdorff --set distance.samples=3 "
        "--mapping viridis --layout single --save-session '";
    first += (dir / "s.json").string();
    first += "' --report '";
    first += (dir / "a.json").string();
    first += "' --screenshot '";
    first += (dir / "a.png").string();
    first += "' --frames 2";
    const GuiRun a = run_gui(first);
    ASSERT_EQ(a.rc, 0) << a.out;
    const auto session = nlohmann::json::parse(test::read_bytes(dir / "s.json"));
    EXPECT_EQ(session.at("mapping"), "mapping.viridis");
    EXPECT_EQ(session.at("layout"), "single");
    EXPECT_EQ(session.at("params").at("metric.distance.samples"), "3");
    std::string second = "--session '";
    second += (dir / "s.json").string();
    second += "' --report '";
    second += (dir / "b.json").string();
    second += "' --screenshot '";
    second += (dir / "b.png").string();
    second += "' --frames 2";
    const GuiRun b = run_gui(second);
    ASSERT_EQ(b.rc, 0) << b.out;
    EXPECT_EQ(report_without_timings(dir / "a.json"), report_without_timings(dir / "b.json"));
    // Same camera, mapping and layout: the view area is the same picture (the panel's status
    // line differs).
    const auto ia = render::Image::decode(test::read_bytes(dir / "a.png"), "a.png");
    const auto ib = render::Image::decode(test::read_bytes(dir / "b.png"), "b.png");
    ASSERT_EQ(ia.width(), ib.width());
    std::size_t differ = 0, coloured = 0;
    for (int y = 0; y < ia.height(); ++y) {
        for (int x = panel + 2; x < ia.width(); ++x) {
            differ += ia.at(x, y) == ib.at(x, y) ? 0 : 1;
            coloured += saturated(ia.at(x, y)) ? 1 : 0;
        }
    }
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(coloured, 10000u);  // the single large view shows the field
}

}  // namespace
}  // namespace meshdiff::gui

// SPDX-License-Identifier: MIT
// The colormap mappings, the shared tables and the `range` parser.
#include "colormaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "colormap_tables.h"
#include "meshdiff/errors.h"
#include "meshdiff/registry.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;
using namespace meshdiff::mapping;

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();

//! The colour as 8-bit "#rrggbb", each channel rounded to the nearest integer.
std::string hex(const Rgba& c)
{
    char buf[8];
    const auto ch = [](float x) { return static_cast<int>(std::lround(x * 255.0)); };
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
    return buf;
}

void expect_rgb(const Rgba& c, double r, double g, double b, double tol = 1e-6)
{
    EXPECT_NEAR(c.r, r, tol);
    EXPECT_NEAR(c.g, g, tol);
    EXPECT_NEAR(c.b, b, tol);
    EXPECT_EQ(c.a, 1.0f);
}

ScalarField field(std::vector<double> v, FieldKind kind = FieldKind::Magnitude)
{
    return {.name = "f", .label = "f", .kind = kind, .values = std::move(v)};
}

ColormapSettings settings(ColormapId id, const std::string& range = "data", bool centre = true)
{
    return {.colormap = id, .range = parse_range(range), .centre = centre};
}

std::vector<ColormapId> all_maps()
{
    std::vector<ColormapId> ids;
    for (const auto& n : colormap_names()) {
        ids.push_back(parse_colormap(n));
    }
    return ids;
}

// Type-7 quantile written out independently of core's quantile_sorted.
double brute_quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    const double h = (static_cast<double>(v.size()) - 1) * q;
    const auto i = static_cast<std::size_t>(std::floor(h));
    const std::size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (h - static_cast<double>(i)) * (v[j] - v[i]);
}

}  // namespace

TEST(ColormapTables, PublishedEndPointsOfViridisCividisCoolwarm)
{
    EXPECT_EQ(hex(sample(ColormapId::Viridis, 0)), "#440154");
    EXPECT_EQ(hex(sample(ColormapId::Viridis, 1)), "#fde725");
    EXPECT_EQ(hex(sample(ColormapId::Cividis, 0)), "#00224e");
    EXPECT_EQ(hex(sample(ColormapId::Cividis, 1)), "#fee838");
    // Moreland 2009: the cool end, the neutral middle and the warm end.
    EXPECT_EQ(hex(sample(ColormapId::Coolwarm, 0)), "#3b4cc0");
    EXPECT_EQ(hex(sample(ColormapId::Coolwarm, 0.5)), "#dddddd");
    EXPECT_EQ(hex(sample(ColormapId::Coolwarm, 1)), "#b40426");
    // Exact table values at the control points.
    expect_rgb(sample(ColormapId::Viridis, 0), 0.267004, 0.004874, 0.329415);
    expect_rgb(sample(ColormapId::Viridis, 128.0 / 255), 0.127568, 0.566949, 0.550556);
    expect_rgb(sample(ColormapId::Viridis, 1), 0.993248, 0.906157, 0.143936);
    expect_rgb(sample(ColormapId::Cividis, 0), 0.0, 0.135112, 0.304751);
    expect_rgb(sample(ColormapId::Cividis, 1), 0.995737, 0.909344, 0.217772);
    // Between control points the lookup is linear: halfway between viridis entries 127 and 128.
    expect_rgb(sample(ColormapId::Viridis, 127.5 / 255), (0.128729 + 0.127568) / 2,
               (0.563265 + 0.566949) / 2, (0.551229 + 0.550556) / 2);
}

TEST(ColormapTables, SizesAndSmoothnessCatchTranscriptionErrors)
{
    EXPECT_EQ(viridis_table().size(), 256u);
    EXPECT_EQ(cividis_table().size(), 256u);
    EXPECT_EQ(coolwarm_table().size(), 33u);
    for (auto t : {viridis_table(), cividis_table(), coolwarm_table()}) {
        for (std::size_t i = 1; i < t.size(); ++i) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_LT(std::abs(t[i][c] - t[i - 1][c]), t.size() == 33 ? 0.17 : 0.02)
                    << "entry " << i << " channel " << c;
                EXPECT_GE(t[i][c], 0.0f);
                EXPECT_LE(t[i][c], 1.0f);
                if (i >= 2 && t.size() == 256) {
                    EXPECT_LT(std::abs(t[i][c] - 2 * t[i - 1][c] + t[i - 2][c]), 0.012)
                        << "entry " << i << " channel " << c;
                }
            }
        }
    }
}

TEST(Colormap, PaperMapsAtEndsAndMiddle)
{
    // Rainbow: blue (low), cyan, green (middle), yellow, red (high), paper §4.
    expect_rgb(sample(ColormapId::Rainbow, 0), 0, 0, 1);
    expect_rgb(sample(ColormapId::Rainbow, 0.25), 0, 1, 1);
    expect_rgb(sample(ColormapId::Rainbow, 0.5), 0, 1, 0);
    expect_rgb(sample(ColormapId::Rainbow, 0.75), 1, 1, 0);
    expect_rgb(sample(ColormapId::Rainbow, 1), 1, 0, 0);
    expect_rgb(sample(ColormapId::Rainbow, 0.125), 0, 0.5, 1);
    expect_rgb(sample(ColormapId::Gray, 0), 0, 0, 0);
    expect_rgb(sample(ColormapId::Gray, 0.3), 0.3, 0.3, 0.3);
    expect_rgb(sample(ColormapId::Gray, 1), 1, 1, 1);
    expect_rgb(sample(ColormapId::WhiteBlackWhite, 0), 1, 1, 1);
    expect_rgb(sample(ColormapId::WhiteBlackWhite, 0.5), 0, 0, 0);
    expect_rgb(sample(ColormapId::WhiteBlackWhite, 1), 1, 1, 1);
    expect_rgb(sample(ColormapId::RedBlackGreen, 0), 1, 0, 0);
    expect_rgb(sample(ColormapId::RedBlackGreen, 0.5), 0, 0, 0);
    expect_rgb(sample(ColormapId::RedBlackGreen, 0.75), 0, 0.5, 0);
    expect_rgb(sample(ColormapId::RedBlackGreen, 1), 0, 1, 0);
}

TEST(Colormap, ClampsOutsideZeroOneAndNanIsLowEnd)
{
    for (ColormapId id : all_maps()) {
        EXPECT_EQ(sample(id, -3), sample(id, 0));
        EXPECT_EQ(sample(id, 7), sample(id, 1));
        EXPECT_EQ(sample(id, nan_v), sample(id, 0));
    }
}

TEST(Colormap, ReverseReadsFromTheOtherEnd)
{
    for (ColormapId id : all_maps()) {
        for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
            EXPECT_EQ(sample(id, t, true), sample(id, 1 - t)) << colormap_name(id) << " " << t;
        }
        std::vector<Rgba> r = ramp(id, true);
        std::reverse(r.begin(), r.end());
        const std::vector<Rgba> f = ramp(id, false);
        ASSERT_EQ(r.size(), f.size());
        for (std::size_t i = 0; i < r.size(); ++i) {
            EXPECT_NEAR(r[i].r, f[i].r, 1e-6);
            EXPECT_NEAR(r[i].g, f[i].g, 1e-6);
            EXPECT_NEAR(r[i].b, f[i].b, 1e-6);
        }
    }
}

TEST(Colormap, RampHas256EntriesFromLowToHigh)
{
    for (ColormapId id : all_maps()) {
        const auto r = ramp(id, false);
        ASSERT_EQ(r.size(), 256u);
        EXPECT_EQ(r.front(), sample(id, 0));
        EXPECT_EQ(r.back(), sample(id, 1));
        EXPECT_EQ(r[51], sample(id, 51.0 / 255));
    }
    // The paper's ramp ends: rainbow blue..red, signed maps white..white and red..green.
    expect_rgb(ramp(ColormapId::Rainbow, false).front(), 0, 0, 1);
    expect_rgb(ramp(ColormapId::Rainbow, false).back(), 1, 0, 0);
    expect_rgb(ramp(ColormapId::WhiteBlackWhite, false).front(), 1, 1, 1);
    expect_rgb(ramp(ColormapId::RedBlackGreen, false).back(), 0, 1, 0);
}

TEST(Colormap, SpecialColoursAreFarFromEveryMap)
{
    for (ColormapId id : all_maps()) {
        for (const Rgba& c : ramp(id, false, 2048)) {
            for (const Rgba& s : {overflow_color, nonfinite_color}) {
                const double d = std::hypot(c.r - s.r, c.g - s.g, c.b - s.b);
                EXPECT_GT(d, 0.25) << colormap_name(id);
            }
        }
    }
    EXPECT_GT(std::hypot(overflow_color.r - nonfinite_color.r, overflow_color.g - nonfinite_color.g,
                         overflow_color.b - nonfinite_color.b),
              0.5);
}

TEST(Colormap, NamesRoundTripAndUnknownNameIsParamError)
{
    EXPECT_EQ(colormap_names().size(), 7u);
    for (ColormapId id : all_maps()) {
        EXPECT_EQ(parse_colormap(colormap_name(id)), id);
    }
    const std::string msg = test::error_message<ParamError>([] { parse_colormap("jet"); });
    EXPECT_NE(msg.find("'jet'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("viridis"), std::string::npos) << msg;
}

TEST(RangeParser, AcceptsTheThreeForms)
{
    EXPECT_EQ(parse_range("data").mode, RangeSpec::Mode::Data);
    EXPECT_EQ(parse_range(" data ").mode, RangeSpec::Mode::Data);
    const RangeSpec f = parse_range("fixed:-1,2.5");
    EXPECT_EQ(f.mode, RangeSpec::Mode::Fixed);
    EXPECT_EQ(f.lo, -1);
    EXPECT_EQ(f.hi, 2.5);
    const RangeSpec g = parse_range("fixed: 1e-3 , +4");
    EXPECT_EQ(g.lo, 1e-3);
    EXPECT_EQ(g.hi, 4);
    const RangeSpec p = parse_range("percentile:5");
    EXPECT_EQ(p.mode, RangeSpec::Mode::Percentile);
    EXPECT_EQ(p.percent, 5);
    EXPECT_EQ(parse_range("percentile:0").percent, 0);
    for (const char* s : {"data", "fixed:-1,2.5", "fixed:0.001,4", "percentile:2.5"}) {
        EXPECT_EQ(parse_range(format_range(parse_range(s))), parse_range(s)) << s;
    }
}

TEST(RangeParser, RejectsBadStringsWithParamError)
{
    for (const char* s : {"",
                          "Data",
                          "median",
                          "data:1",
                          "fixed",
                          "fixed:",
                          "fixed:1",
                          "fixed:1,2,3",
                          "fixed:2,1",
                          "fixed:1,1",
                          "fixed:a,2",
                          "fixed:1,2x",
                          "fixed:nan,1",
                          "fixed:1,inf",
                          "fixed:,1",
                          "percentile:",
                          "percentile:50",
                          "percentile:-1",
                          "percentile:x",
                          "percentile:5,6",
                          "Fixed:1,2",
                          "fixed;1,2"}) {
        const std::string msg = test::error_message<ParamError>([&] { parse_range(s); });
        EXPECT_EQ(msg.rfind("range: '" + std::string(s) + "'", 0), 0u) << s << ": " << msg;
        EXPECT_NE(msg.find("fixed:LO,HI"), std::string::npos) << msg;
    }
}

TEST(RangeResolve, DataIgnoresOverflowAndNonFinite)
{
    const std::vector<double> v = {1, 5, 4e10, nan_v, -inf_v, 3, -5e10};
    const MapRange r = resolve_range(v, parse_range("data"), false, default_overflow_threshold);
    EXPECT_EQ(r.lo, 1);
    EXPECT_EQ(r.hi, 5);
    const MapRange wide = resolve_range(v, parse_range("data"), false, 1e11);
    EXPECT_EQ(wide.lo, -5e10);
    EXPECT_EQ(wide.hi, 4e10);
}

TEST(RangeResolve, PercentileMatchesBruteForce)
{
    std::vector<double> v;
    std::uint64_t x = 12345;
    for (int i = 0; i < 1001; ++i) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        v.push_back(static_cast<double>(x >> 11) / 9007199254740992.0 * 10 - 3);
    }
    std::vector<double> valid = v;
    v.push_back(nan_v);
    v.push_back(1e12);
    for (double p : {0.0, 1.0, 5.0, 12.5, 49.0}) {
        const MapRange r =
            resolve_range(v, parse_range("percentile:" + std::to_string(p)), false, 3.4e10);
        EXPECT_NEAR(r.lo, brute_quantile(valid, p / 100), 1e-12) << p;
        EXPECT_NEAR(r.hi, brute_quantile(valid, 1 - p / 100), 1e-12) << p;
    }
    const MapRange d = resolve_range(v, parse_range("percentile:0"), false, 3.4e10);
    EXPECT_EQ(d.lo, *std::min_element(valid.begin(), valid.end()));
    EXPECT_EQ(d.hi, *std::max_element(valid.begin(), valid.end()));
}

TEST(RangeResolve, FixedCentredAndEmpty)
{
    const std::vector<double> v = {-0.5, 0.25};
    const MapRange f = resolve_range(v, parse_range("fixed:-1,2"), false, 3.4e10);
    EXPECT_EQ(f.lo, -1);
    EXPECT_EQ(f.hi, 2);
    const MapRange fc = resolve_range(v, parse_range("fixed:-1,2"), true, 3.4e10);
    EXPECT_EQ(fc.lo, -2);
    EXPECT_EQ(fc.hi, 2);
    const MapRange dc = resolve_range(v, parse_range("data"), true, 3.4e10);
    EXPECT_EQ(dc.lo, -0.5);
    EXPECT_EQ(dc.hi, 0.5);
    const MapRange none = resolve_range({nan_v, 1e20}, parse_range("data"), false, 3.4e10);
    EXPECT_EQ(none.lo, 0);
    EXPECT_EQ(none.hi, 1);
    const MapRange none_c = resolve_range({}, parse_range("percentile:5"), true, 3.4e10);
    EXPECT_EQ(none_c.lo, -1);
    EXPECT_EQ(none_c.hi, 1);
}

TEST(PseudoColor, DataRangeMapsMinToLowEndAndMaxToHighEnd)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);  // 4 vertices
    const ScalarField f = field({2, 4, 6, 10});
    const MappingOutput out =
        colormaps::pseudo_color({.mesh = mesh, .field = f}, settings(ColormapId::Rainbow));
    EXPECT_EQ(out.range.lo, 2);
    EXPECT_EQ(out.range.hi, 10);
    ASSERT_EQ(out.colors.size(), 4u);
    expect_rgb(out.colors[0], 0, 0, 1);
    expect_rgb(out.colors[1], 0, 1, 1);  // t = 0.25
    expect_rgb(out.colors[2], 0, 1, 0);  // t = 0.5
    expect_rgb(out.colors[3], 1, 0, 0);
    EXPECT_EQ(out.ramp.size(), 256u);
    EXPECT_TRUE(out.legend.empty());
    EXPECT_TRUE(out.geometry.positions.empty());
}

TEST(PseudoColor, FixedRangeClampsOutsideValues)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({-5, 0.5, 1, 99});
    const MappingOutput out = colormaps::pseudo_color({.mesh = mesh, .field = f},
                                                      settings(ColormapId::Gray, "fixed:0,1"));
    expect_rgb(out.colors[0], 0, 0, 0);
    expect_rgb(out.colors[1], 0.5, 0.5, 0.5);
    expect_rgb(out.colors[2], 1, 1, 1);
    expect_rgb(out.colors[3], 1, 1, 1);
    EXPECT_EQ(out.range.lo, 0);
    EXPECT_EQ(out.range.hi, 1);
}

TEST(PseudoColor, SignedFieldIsCentredOnZero)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({-1, 0, 3, 1.5}, FieldKind::Signed);
    const MappingOutput out =
        colormaps::pseudo_color({.mesh = mesh, .field = f}, settings(ColormapId::WhiteBlackWhite));
    EXPECT_EQ(out.range.lo, -3);
    EXPECT_EQ(out.range.hi, 3);
    expect_rgb(out.colors[0], 1.0 / 3, 1.0 / 3, 1.0 / 3);  // t = 1/3
    expect_rgb(out.colors[1], 0, 0, 0);                    // zero is black
    expect_rgb(out.colors[2], 1, 1, 1);
    expect_rgb(out.colors[3], 0.5, 0.5, 0.5);  // t = 0.75
    const MappingOutput rbg =
        colormaps::pseudo_color({.mesh = mesh, .field = f}, settings(ColormapId::RedBlackGreen));
    expect_rgb(rbg.colors[0], 1.0 / 3, 0, 0);  // negative: towards red
    expect_rgb(rbg.colors[2], 0, 1, 0);        // positive: green
    // centre = false: the data range [-1, 3], zero at t = 0.25.
    const MappingOutput off = colormaps::pseudo_color(
        {.mesh = mesh, .field = f}, settings(ColormapId::WhiteBlackWhite, "data", false));
    EXPECT_EQ(off.range.lo, -1);
    EXPECT_EQ(off.range.hi, 3);
    expect_rgb(off.colors[1], 0.5, 0.5, 0.5);
    // An unsigned field is never centred.
    const ScalarField m = field({-1, 0, 3, 1.5});
    const MappingOutput mag =
        colormaps::pseudo_color({.mesh = mesh, .field = m}, settings(ColormapId::WhiteBlackWhite));
    EXPECT_EQ(mag.range.lo, -1);
}

TEST(PseudoColor, DegenerateRanges)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    // Identical meshes: every difference 0 is the low end (the paper's blue)...
    const MappingOutput zero = colormaps::pseudo_color({.mesh = mesh, .field = field({0, 0, 0, 0})},
                                                       settings(ColormapId::Rainbow));
    EXPECT_EQ(zero.range.lo, 0);
    EXPECT_EQ(zero.range.hi, 0);
    expect_rgb(zero.colors[2], 0, 0, 1);
    // ...and a centred signed zero field takes the middle colour.
    const MappingOutput s =
        colormaps::pseudo_color({.mesh = mesh, .field = field({0, 0, 0, 0}, FieldKind::Signed)},
                                settings(ColormapId::RedBlackGreen));
    expect_rgb(s.colors[0], 0, 0, 0);
}

TEST(PseudoColor, OverflowAndNonFiniteGetDistinctColoursCountedInLegend)
{
    const TriangleMesh mesh = shapes::plane_grid(2, 2);  // 9 vertices
    const ScalarField f = field({0, 1, 4e10, nan_v, inf_v, -5e10, 2, 1, -inf_v});
    const MappingOutput out =
        colormaps::pseudo_color({.mesh = mesh, .field = f}, settings(ColormapId::Viridis));
    EXPECT_EQ(out.range.lo, 0);
    EXPECT_EQ(out.range.hi, 2);
    EXPECT_EQ(out.colors[2], overflow_color);
    EXPECT_EQ(out.colors[5], overflow_color);
    EXPECT_EQ(out.colors[3], nonfinite_color);
    EXPECT_EQ(out.colors[4], nonfinite_color);
    EXPECT_EQ(out.colors[8], nonfinite_color);
    EXPECT_EQ(out.colors[6], sample(ColormapId::Viridis, 1));
    ASSERT_EQ(out.legend.size(), 2u);
    EXPECT_EQ(out.legend[0].color, overflow_color);
    EXPECT_EQ(out.legend[0].label, "overflow (|v| > 3.4e+10): 2 vertices");
    EXPECT_EQ(out.legend[1].color, nonfinite_color);
    EXPECT_EQ(out.legend[1].label, "undefined (NaN or infinite): 3 vertices");

    ColormapSettings wide = settings(ColormapId::Viridis);
    wide.overflow_threshold = 1e11;
    const MappingOutput w = colormaps::pseudo_color({.mesh = mesh, .field = f}, wide);
    ASSERT_EQ(w.legend.size(), 1u);
    EXPECT_EQ(w.range.lo, -5e10);
    EXPECT_EQ(w.colors[2], sample(ColormapId::Viridis, 1));
}

TEST(PseudoColor, FieldOfWrongSizeIsInvalidInput)
{
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({1, 2, 3});
    const std::string msg = test::error_message<InvalidInputError>(
        [&] { colormaps::pseudo_color({.mesh = mesh, .field = f}, settings(ColormapId::Gray)); });
    EXPECT_NE(msg.find("3 values"), std::string::npos) << msg;
    EXPECT_NE(msg.find("4 vertices"), std::string::npos) << msg;
}

TEST(ColormapParams, SpecsAreValidAndSettingsReadThem)
{
    EXPECT_NO_THROW(validate_specs(colormap_param_specs(false)));
    EXPECT_NO_THROW(validate_specs(colormap_param_specs(true)));
    ParamSet p(colormap_param_specs(true, ColormapId::Viridis));
    EXPECT_EQ(colormap_settings(p).colormap, ColormapId::Viridis);
    p.set_text("colormap", "coolwarm");
    p.set_text("reverse", "true");
    p.set_text("range", "percentile:2");
    p.set_text("centre", "false");
    const ColormapSettings s = colormap_settings(p);
    EXPECT_EQ(s.colormap, ColormapId::Coolwarm);
    EXPECT_TRUE(s.reverse);
    EXPECT_EQ(s.range, parse_range("percentile:2"));
    EXPECT_FALSE(s.centre);
    p.set_text("range", "fixed:3");
    EXPECT_THROW(colormap_settings(p), ParamError);
}

TEST(ColormapPlugin, RegistersSevenMappingsThatColourThroughTheRegistry)
{
    Registry registry;
    registry.load_library(test::plugin_dir() / "mapping.colormaps.so");
    ASSERT_TRUE(registry.load_errors().empty()) << registry.load_errors().front().reason;
    EXPECT_EQ(registry.components(ComponentKind::Mapping).size(), 7u);
    const TriangleMesh mesh = shapes::plane_grid(1, 1);
    const ScalarField f = field({0, 1, 2, 4});
    for (const auto& name : colormap_names()) {
        const ComponentInfo& info = registry.find(ComponentKind::Mapping, name);
        EXPECT_EQ(info.id, "mapping." + name);
        const MappingOutput out =
            registry.mapping(info).map({.mesh = mesh, .field = f}, ParamSet(info.params));
        EXPECT_EQ(out.colors[3], sample(parse_colormap(name), 1)) << name;
        EXPECT_EQ(out.colors[2], sample(parse_colormap(name), 0.5)) << name;
    }
}

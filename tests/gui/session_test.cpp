// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "session.h"
#include "test_support.h"

namespace meshdiff::gui {
namespace {

TEST(Session, RoundTripsThroughAFile)
{
    Session s;
    s.base = "gen:sphere";
    s.other = "/data/bunny.ply";
    s.metrics = {"metric.distance", "metric.hausdorff"};
    s.overrides = {{"metric.distance.samples", "12"}, {"mapping.rainbow.range", "percentile:95"}};
    s.field = "distance";
    s.mapping = "mapping.viridis";
    s.simplifier = "simplifier.quadric";
    s.simplify_ratio = 0.25;
    s.camera = Orbit{.azimuth = -12.5, .elevation = 44, .zoom = 0.3, .pan = {0.1, -2, 3}};
    s.layout = Layout::Overlay;
    s.shading = "wireframe";
    s.seed = 42;
    s.both_directions = true;
    const auto path = test::temp_dir() / "s.json";
    save_session(path, s);
    const Session t = load_session(path);
    EXPECT_EQ(t.base, s.base);
    EXPECT_EQ(t.other, s.other);
    EXPECT_EQ(t.metrics, s.metrics);
    EXPECT_EQ(t.overrides, s.overrides);
    EXPECT_EQ(t.field, s.field);
    EXPECT_EQ(t.mapping, s.mapping);
    EXPECT_EQ(t.simplifier, s.simplifier);
    EXPECT_EQ(t.simplify_ratio, 0.25);
    EXPECT_EQ(t.camera.azimuth, -12.5);
    EXPECT_EQ(t.camera.elevation, 44);
    EXPECT_EQ(t.camera.zoom, 0.3);
    EXPECT_EQ(t.camera.pan.y, -2);
    EXPECT_EQ(t.layout, Layout::Overlay);
    EXPECT_EQ(t.shading, "wireframe");
    EXPECT_EQ(t.seed, 42u);
    EXPECT_TRUE(t.both_directions);
    EXPECT_EQ(session_to_json(t).dump(), session_to_json(s).dump());
}

TEST(Session, BadFilesAreRefusedWithTheirName)
{
    const auto dir = test::temp_dir();
    write_file_atomic(dir / "a.json", "{ not json");
    const std::string m1 = test::error_message<IOError>([&] { load_session(dir / "a.json"); });
    EXPECT_NE(m1.find("a.json"), std::string::npos) << m1;
    write_file_atomic(dir / "b.json", R"({"format": "something else"})");
    EXPECT_THROW(load_session(dir / "b.json"), ParamError);
    auto j = session_to_json(Session{});
    j["camera"]["zoom"] = -1;
    EXPECT_THROW(session_from_json(j, "c.json"), ParamError);
    j = session_to_json(Session{});
    j.erase("metrics");
    const std::string m2 = test::error_message<ParamError>([&] { session_from_json(j, "d.json"); });
    EXPECT_NE(m2.find("d.json"), std::string::npos) << m2;
    EXPECT_THROW(parse_layout("tiled"), ParamError);
    EXPECT_THROW(load_session(dir / "missing.json"), IOError);
}

}  // namespace
}  // namespace meshdiff::gui

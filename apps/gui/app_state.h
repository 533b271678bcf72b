// SPDX-License-Identifier: MIT
// The state of the ImGui host (internal to meshdiff-gui): the App and what its parts share. Its
// methods are spread by topic: app.cpp (jobs, sessions, mapping), app_views.cpp (the three views
// and picking), app_panels.cpp (the panel, numbers, colour bar, inspector, exports) and
// app_loop.cpp (the frame and the window).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>

#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/engine/figure_range.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/output_files.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/figures.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/spatial.h"
#include "app_log.h"
#include "meshdiff/log.h"
#include "numbers_model.h"
#include "session.h"
#include "meshdiff/engine/simplify.h"
#include "view_camera.h"
#include "view_proxy.h"
#include "widget_model.h"
#include "app.h"
#include "view_target.h"
#include "worker.h"

namespace meshdiff::gui {

using render::GpuMesh;
using render::Image;

constexpr float panel_width = 430;
//! Triangles of a view's proxy while the camera moves (view_proxy.h).
constexpr std::size_t proxy_faces = 20000;
constexpr Rgba neutral{0.78f, 0.78f, 0.78f, 1};
constexpr Rgba other_tint{0.62f, 0.72f, 0.86f, 1};

inline double as_double(const ParamValue& v)
{
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
        return double(*i);
    }
    if (const auto* d = std::get_if<double>(&v)) {
        return *d;
    }
    return 0;
}

inline ImU32 to_imgui(const Rgba& c)
{
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1));
}

//! The ramp colour at t in [0, 1] (nearest entry).
inline Rgba ramp_at(const std::vector<Rgba>& ramp, double t)
{
    if (ramp.empty()) {
        return neutral;
    }
    const double x = std::clamp(t, 0.0, 1.0) * double(ramp.size() - 1);
    return ramp[static_cast<std::size_t>(std::lround(x))];
}

//! One comparison: the engine's output plus what the views and the inspector need.
struct CompareOutputHolder
{
    engine::CompareOutput out;
    TriangleMesh other;
    std::string base_name, other_name;
    std::string simplify_line;  //!< the simplifier's summary line when OTHER came from one
    mutable std::unique_ptr<TriangleBvh> other_bvh, base_bvh;  //!< built on the first pick
};

//! One finished comparison to flip between.
struct ResultEntry
{
    std::string name;
    std::shared_ptr<const CompareOutputHolder> holder;
};

enum class ViewKind { Base, Other, Difference };

struct ViewSlot
{
    ViewKind kind;
    float x, y, w, h;  //!< the image rectangle in window pixels
    std::unique_ptr<ViewTarget> target = std::make_unique<ViewTarget>();
};

struct PickInfo
{
    bool on_base = true;
    std::uint32_t vertex = 0;
    Vec3 position;
    ClosestPoint partner;  //!< the comparison pair on the other mesh
    Vec3 partner_point;    //!< its point
};

class App
{
public:
    App(const AppOptions& o, GLFWwindow* window, const app::AppLog* log = nullptr);
    void frame();
    bool done() const { return done_; }
    //! A scripted run (`--screenshot`) that showed an error: run_app returns 1.
    bool failed() const { return failed_; }
    //! Nothing animates and no script waits: the loop may sleep until an event.
    bool waiting() const
    {
        return options_.screenshot.empty() && !playing_ && !remap_ && !recolour_ && !proxy_drawn_ &&
               options_.inspect_x < 0 && (exported_ || results_.empty());
    }
    void drop(const std::vector<std::string>& paths);

private:
    // --- state changes
    void set_error(const std::string& message);
    void set_status(const std::string& message);
    ParamOverrides all_overrides() const;
    std::vector<std::string> selected_metrics() const;
    void request_compare();
    void request_simplify();
    void finish_result(std::shared_ptr<CompareOutputHolder> h, const std::string& name);
    void select_result(std::size_t i);
    void remap();
    void recolour();
    void apply_session(const Session& s);
    Session current_session() const;
    const ComponentInfo& active_mapping() const;
    const ScalarField* current_field() const;
    void draw_numbers();
    // --- drawing
    void layout_views(float w, float h);
    void render_views();
    void draw_panel();
    void draw_views();
    bool draw_editor(ParamEditor& editor);
    void draw_color_bar();
    void draw_range_slider(const ScalarField& f);
    void draw_inspect();
    void draw_log();
    void save_views(const std::string& dir);
    //! The three view PNGs into `dir` (made if missing). \throw IOError
    void write_views(const std::string& dir);
    void handle_view_input(ViewSlot& v);
    void pick(const ViewSlot& v, double px, double py);
    Aabb scene_box() const;
    //! One export ("report", "csv", "ply"), as `meshdiff compare` writes it. \throw Error
    void write_export(const std::string& what, const std::string& path);
    void export_file(const std::string& what, const std::string& path);
    //! The report, CSV and fields PLY (those with a name), the view PNGs (`views` non-empty) and
    //! the session (`session` non-empty) in one OutputBatch: all appear, or none does.
    void export_all(const std::string& report, const std::string& csv, const std::string& ply,
                    const std::string& views, const std::string& session);

    GLFWwindow* window_;
    AppOptions options_;
    const app::AppLog* log_;       //!< its last lines make the Log panel; null: no panel
    float panel_w_ = panel_width;  //!< the panel's width, as the user resized it
    bool full_range_ = false;      //!< "Data range" pressed: the mapping's own range, not clip:99
    // While the camera moves: coarse stand-ins of the views' meshes (view_proxy.h).
    ProxyMesh proxy_base_, proxy_other_;
    std::unique_ptr<GpuMesh> gpu_proxy_base_, gpu_proxy_other_, gpu_proxy_diff_;
    std::string drawn_camera_;  //!< the camera of the last drawing
    std::chrono::steady_clock::time_point last_motion_{};
    bool proxy_drawn_ = false;  //!< the views show proxies: full resolution follows at rest
    // --orbit N: the frames' drawing times while the camera turns, then the one at rest.
    int orbit_done_ = 0;
    std::vector<double> orbit_ms_;
    bool orbit_reported_ = false;
    Registry reg_;
    std::map<std::string, ParamEditor> editors_;  //!< every metric, mapping and simplifier
    std::map<std::string, bool> metric_on_;
    std::map<std::string, std::string> text_edits_;  //!< String widgets being typed in
    ParamOverrides extra_overrides_;                 //!< `--set` for readers and the like
    std::string base_path_, other_path_;
    std::string loaded_base_path_;
    std::shared_ptr<const TriangleMesh> loaded_base_;
    std::vector<ResultEntry> results_;
    std::size_t current_ = 0;
    std::string field_name_, mapping_id_;  //!< mapping_id_ empty: the CLI's choice
    std::string simplifier_id_;
    double simplify_ratio_ = 0.1;
    std::uint64_t seed_ = 0;
    bool both_directions_ = false;
    Layout layout_ = Layout::SideBySide;
    render::Shading shading_ = render::Shading::Smooth;
    std::string shading_name_ = "smooth";
    Orbit orbit_;
    float opacity_ = 1;
    bool playing_ = false;
    double anim_t_ = 1, anim_seconds_ = 4;

    std::unique_ptr<render::MeshRenderer> renderer_;
    std::unique_ptr<GpuMesh> gpu_base_, gpu_other_, gpu_diff_, gpu_extra_;
    const void* uploaded_base_ = nullptr;
    const void* uploaded_other_ = nullptr;
    bool remap_ = false, recolour_ = false;
    MappingOutput mapped_;
    Histogram histogram_;  //!< the report's histogram of the current field (empty: none)
    std::vector<ViewSlot> views_;
    std::optional<PickInfo> pick_;
    ImVec2 press_pos_{0, 0};
    bool dragging_ = false;

    Worker worker_;
    std::string status_, error_;
    std::string session_path_ = "session.json", shot_dir_ = ".";
    std::string report_path_ = "report.json", csv_path_ = "fields.csv", ply_path_ = "fields.ply";
    int idle_frames_ = 0;
    std::uint64_t scene_version_ = 0;  //!< bumped whenever a GPU mesh or its colours change
    std::string drawn_key_;            //!< what the view targets show now
    double render_ms_ = 0;    //!< the last drawing of the views (after glFinish), milliseconds
    double recolour_ms_ = 0;  //!< the last colour-buffer update, milliseconds
    double map_ms_ = 0;       //!< the last remap (upload when new, mapping), milliseconds
    //! Frames that only drew the panel (the views unchanged): count and total milliseconds.
    int plain_frames_ = 0;
    double plain_ms_ = 0;
    bool prev_plain_ = false, drew_views_ = false;
    bool exported_ = false;
    bool done_ = false;
    bool failed_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_frame_ = start_;
};

}  // namespace meshdiff::gui

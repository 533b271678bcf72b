// SPDX-License-Identifier: MIT
// The ImGui loop: a panel on the left, three views (BASE, OTHER, the field on BASE) sharing one
// camera (paper Figure 5), computations on a worker thread. Everything numeric is done by the
// CLI library; this file only arranges widgets and GL targets.
#include "app.h"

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

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>

#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/spatial.h"
#include "numbers_model.h"
#include "session.h"
#include "meshdiff/engine/simplify.h"
#include "view_camera.h"
#include "widget_model.h"

namespace meshdiff::gui {

namespace {

using render::GpuMesh;
using render::Image;

constexpr float panel_width = 430;
constexpr Rgba neutral{0.78f, 0.78f, 0.78f, 1};
constexpr Rgba other_tint{0.62f, 0.72f, 0.86f, 1};

//! A plain (single-sample) colour texture + depth framebuffer that ImGui can show as an image.
class ViewTarget
{
public:
    ViewTarget() = default;
    ViewTarget(const ViewTarget&) = delete;
    ViewTarget& operator=(const ViewTarget&) = delete;
    ~ViewTarget() { release(); }

    void resize(int w, int h)
    {
        w = std::max(w, 1);
        h = std::max(h, 1);
        if (w == width_ && h == height_) {
            return;
        }
        release();
        width_ = w;
        height_ = h;
        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            release();
            throw render::GraphicsError("gui: view framebuffer incomplete (status " +
                                        std::to_string(status) + ")");
        }
    }
    void bind() const
    {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, width_, height_);
    }
    Image read() const
    {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        Image img(width_, height_);
        std::vector<render::Rgba8> rows(img.pixels().size());
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        const auto w = static_cast<std::size_t>(width_);
        for (int y = 0; y < height_; ++y) {
            std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * w), w,
                        img.pixels().begin() + static_cast<std::ptrdiff_t>(y * w));
        }
        return img;
    }
    unsigned texture() const { return texture_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release()
    {
        if (fbo_) {
            glDeleteFramebuffers(1, &fbo_);
            glDeleteRenderbuffers(1, &depth_);
            glDeleteTextures(1, &texture_);
        }
        fbo_ = depth_ = texture_ = 0;
        width_ = height_ = 0;
    }
    GLuint fbo_ = 0, depth_ = 0, texture_ = 0;
    int width_ = 0, height_ = 0;
};

//! The back buffer of the window (read before swapping), row 0 at the top.
Image read_window(int w, int h)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image img(w, h);
    std::vector<render::Rgba8> rows(img.pixels().size());
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const auto ww = static_cast<std::size_t>(w);
    for (int y = 0; y < h; ++y) {
        std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * ww), ww,
                    img.pixels().begin() + static_cast<std::ptrdiff_t>(y * ww));
    }
    for (auto& p : img.pixels()) {
        p.a = 255;
    }
    return img;
}

double as_double(const ParamValue& v)
{
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
        return double(*i);
    }
    if (const auto* d = std::get_if<double>(&v)) {
        return *d;
    }
    return 0;
}

ImU32 to_imgui(const Rgba& c)
{
    return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1));
}

//! The ramp colour at t in [0, 1] (nearest entry).
Rgba ramp_at(const std::vector<Rgba>& ramp, double t)
{
    if (ramp.empty()) {
        return neutral;
    }
    const double x = std::clamp(t, 0.0, 1.0) * double(ramp.size() - 1);
    return ramp[static_cast<std::size_t>(std::lround(x))];
}

//! One comparison: the CLI's output plus what the views and the inspector need.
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

}  // namespace

namespace {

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

//! The worker thread and what it shares with the UI thread.
class Worker
{
public:
    //! The work runs on the worker thread and returns what the UI thread applies once it ends.
    using Work = std::function<std::function<void()>(Progress&)>;
    //! The error text of a job that ended by Cancel (a status, not an error).
    static constexpr const char* cancelled_text =
        "\x01"
        "cancelled";

    //! A job still running when the window closes is cancelled, then waited for.
    ~Worker()
    {
        cancel();
        join();
    }
    bool busy() const { return running_.load(); }
    void start(std::string name, Work work)
    {
        join();
        name_ = std::move(name);
        {
            std::lock_guard lock(mutex_);
            fraction_ = 0;
            stage_ = "starting";
            finish_ = nullptr;
            error_.clear();
        }
        progress_ = std::make_unique<Progress>([this](double f, std::string_view stage) {
            std::lock_guard lock(mutex_);
            fraction_ = f;
            stage_ = std::string(stage);
            return true;
        });
        running_ = true;
        thread_ = std::thread([this, work = std::move(work)] {
            std::function<void()> finish;
            std::string error;
            try {
                finish = work(*progress_);
            } catch (const Cancelled&) {
                error = cancelled_text;
            } catch (const std::exception& e) {
                error = e.what();
            }
            std::lock_guard lock(mutex_);
            finish_ = std::move(finish);
            error_ = std::move(error);
            running_ = false;
        });
    }
    void cancel()
    {
        if (progress_) {
            progress_->cancel();
        }
    }
    //! On the UI thread: once the work ended, its result closure and error (then forgets them).
    bool collect(std::function<void()>& finish, std::string& error)
    {
        if (running_ || !thread_.joinable()) {
            return false;
        }
        join();
        std::lock_guard lock(mutex_);
        finish = std::move(finish_);
        error = std::move(error_);
        finish_ = nullptr;
        return true;
    }
    std::pair<double, std::string> state()
    {
        std::lock_guard lock(mutex_);
        return {fraction_, stage_};
    }
    const std::string& name() const { return name_; }

private:
    void join()
    {
        if (thread_.joinable()) {
            thread_.join();
        }
    }
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::unique_ptr<Progress> progress_;
    std::mutex mutex_;
    double fraction_ = 0;
    std::string stage_, name_, error_;
    std::function<void()> finish_;
};

class App
{
public:
    App(const AppOptions& o, GLFWwindow* window);
    void frame();
    bool done() const { return done_; }
    //! Nothing animates and no script waits: the loop may sleep until an event.
    bool waiting() const
    {
        return options_.screenshot.empty() && !playing_ && !remap_ && !recolour_ &&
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
    void draw_inspect();
    void save_views(const std::string& dir);
    void handle_view_input(ViewSlot& v);
    void pick(const ViewSlot& v, double px, double py);
    Aabb scene_box() const;
    void export_file(const std::string& what, const std::string& path);

    GLFWwindow* window_;
    AppOptions options_;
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
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_frame_ = start_;
};

App::App(const AppOptions& o, GLFWwindow* window) : window_(window), options_(o)
{
    std::vector<std::filesystem::path> extra(o.plugin_dirs.begin(), o.plugin_dirs.end());
    for (const auto& dir : Registry::default_plugin_dirs(extra)) {
        reg_.load_directory(dir);
    }
    for (const auto& e : reg_.load_errors()) {
        std::cout << "meshdiff-gui: warning: plugin " << e.path << ": " << e.reason << std::endl;
    }
    for (auto kind : {ComponentKind::Metric, ComponentKind::Mapping, ComponentKind::Simplifier}) {
        for (const ComponentInfo* c : reg_.components(kind)) {
            editors_.emplace(c->id, ParamEditor(*c));
            if (kind == ComponentKind::Metric) {
                metric_on_[c->id] = false;
            }
            if (kind == ComponentKind::Simplifier && simplifier_id_.empty()) {
                simplifier_id_ = c->id;
            }
        }
    }
    if (reg_.try_find(ComponentKind::Simplifier, "quadric")) {
        simplifier_id_ = "simplifier.quadric";
    }
    renderer_ = std::make_unique<render::MeshRenderer>();
    Session s;
    s.base = o.base;
    s.other = o.other;
    s.metrics = o.metrics.empty() ? std::vector<std::string>{"distance"} : o.metrics;
    s.overrides = o.overrides;
    s.field = o.field;
    s.mapping = o.mapping;
    s.simplifier = simplifier_id_;
    try {
        if (!o.session.empty()) {
            s = load_session(o.session);
            session_path_ = o.session;
        }
        if (!o.layout.empty()) {
            s.layout = parse_layout(o.layout);
        }
        if (!o.shading.empty()) {
            s.shading = o.shading;
        }
        apply_session(s);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
    if (!o.simplify.empty()) {
        const auto colon = o.simplify.rfind(':');
        try {
            simplifier_id_ = reg_.find(ComponentKind::Simplifier, o.simplify.substr(0, colon)).id;
            if (colon != std::string::npos) {
                simplify_ratio_ = std::stod(o.simplify.substr(colon + 1));
            }
            request_simplify();
        } catch (const std::exception& e) {
            set_error("--simplify " + o.simplify + ": " + e.what());
        }
    } else if (!base_path_.empty() && !other_path_.empty()) {
        request_compare();
    } else if (error_.empty()) {
        set_status("open two meshes: type the paths, or drop files onto the window");
    }
}

void App::set_error(const std::string& message)
{
    error_ = message;
    std::cout << "meshdiff-gui: error: " << message << std::endl;
}

void App::set_status(const std::string& message)
{
    status_ = message;
    std::cout << "meshdiff-gui: " << message << std::endl;
}

void App::apply_session(const Session& s)
{
    base_path_ = s.base;
    other_path_ = s.other;
    for (auto& [id, on] : metric_on_) {
        on = false;
    }
    for (const auto& m : s.metrics) {
        metric_on_[reg_.find(ComponentKind::Metric, m).id] = true;
    }
    for (auto& [id, ed] : editors_) {
        ed.reset();
        ed.apply(s.overrides);
    }
    extra_overrides_.clear();
    for (const auto& [k, v] : s.overrides) {
        const auto owner = k.substr(0, k.rfind('.'));
        const bool edited = std::any_of(editors_.begin(), editors_.end(), [&](const auto& e) {
            return owner == e.first || owner == e.first.substr(e.first.find('.') + 1);
        });
        if (!edited) {
            extra_overrides_[k] = v;
        }
    }
    field_name_ = s.field;
    mapping_id_ = s.mapping.empty() ? "" : reg_.find(ComponentKind::Mapping, s.mapping).id;
    if (!s.simplifier.empty()) {
        simplifier_id_ = reg_.find(ComponentKind::Simplifier, s.simplifier).id;
    }
    simplify_ratio_ = s.simplify_ratio;
    orbit_ = s.camera;
    layout_ = s.layout;
    shading_ = render::parse_shading(s.shading);
    shading_name_ = s.shading;
    seed_ = s.seed;
    both_directions_ = s.both_directions;
    text_edits_.clear();
    remap_ = true;
}

Session App::current_session() const
{
    Session s;
    s.base = base_path_;
    s.other = other_path_;
    s.metrics = selected_metrics();
    s.overrides = all_overrides();
    s.field = field_name_;
    s.mapping = mapping_id_;
    s.simplifier = simplifier_id_;
    s.simplify_ratio = simplify_ratio_;
    s.camera = orbit_;
    s.layout = layout_;
    s.shading = shading_name_;
    s.seed = seed_;
    s.both_directions = both_directions_;
    return s;
}

ParamOverrides App::all_overrides() const
{
    ParamOverrides out = extra_overrides_;
    for (const auto& [id, ed] : editors_) {
        for (const auto& [k, v] : ed.overrides()) {
            out[k] = v;
        }
    }
    return out;
}

std::vector<std::string> App::selected_metrics() const
{
    std::vector<std::string> out;
    for (const auto& [id, on] : metric_on_) {
        if (on) {
            out.push_back(id);
        }
    }
    return out;
}

void App::request_compare()
{
    if (worker_.busy()) {
        return;
    }
    error_.clear();
    if (base_path_.empty() || other_path_.empty()) {
        set_error("give both BASE and OTHER");
        return;
    }
    engine::CompareSettings s;
    s.base = base_path_;
    s.other = other_path_;
    s.metrics = selected_metrics();
    if (s.metrics.empty()) {
        set_error("pick at least one metric");
        return;
    }
    s.overrides = all_overrides();
    s.both_directions = both_directions_;
    s.seed = seed_;
    std::shared_ptr<const TriangleMesh> cached =
        loaded_base_path_ == base_path_ ? loaded_base_ : nullptr;
    set_status("comparing " + s.base + " with " + s.other);
    worker_.start("compare", [this, s, cached](Progress& progress) -> std::function<void()> {
        const auto t0 = std::chrono::steady_clock::now();
        TriangleMesh base = cached ? *cached : load_mesh(reg_, s.base, s.overrides, progress);
        TriangleMesh other = load_mesh(reg_, s.other, s.overrides, progress);
        const double load_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto h = std::make_shared<CompareOutputHolder>();
        h->out = engine::compare_meshes(reg_, std::move(base), other, s, progress, load_s);
        h->other = std::move(other);
        h->base_name = s.base;
        h->other_name = s.other;
        return [this, h, path = s.base] {
            if (loaded_base_path_ != path) {
                loaded_base_ = std::make_shared<const TriangleMesh>(h->out.base);
                loaded_base_path_ = path;
            }
            finish_result(h, std::filesystem::path(h->other_name).filename().string());
        };
    });
}

void App::request_simplify()
{
    if (worker_.busy()) {
        return;
    }
    error_.clear();
    if (base_path_.empty()) {
        set_error("give BASE first");
        return;
    }
    engine::CompareSettings s;
    s.base = base_path_;
    s.metrics = selected_metrics();
    if (s.metrics.empty()) {
        set_error("pick at least one metric");
        return;
    }
    s.overrides = all_overrides();
    s.both_directions = both_directions_;
    s.seed = seed_;
    const std::string method = simplifier_id_;
    const double ratio = simplify_ratio_;
    std::shared_ptr<const TriangleMesh> cached =
        loaded_base_path_ == base_path_ ? loaded_base_ : nullptr;
    set_status("simplifying " + s.base + " with " + method);
    worker_.start(
        "simplify",
        [this, s, cached, method, ratio](Progress& progress) mutable -> std::function<void()> {
            TriangleMesh base = cached ? *cached : load_mesh(reg_, s.base, s.overrides, progress);
            engine::TargetSpec target;
            target.kind = SimplifyTarget::Kind::Ratio;
            target.value = ratio;
            engine::SimplifyRun run =
                engine::run_simplify(reg_, base, s.base, method, target, s.overrides, progress);
            auto h = std::make_shared<CompareOutputHolder>();
            h->simplify_line = engine::format_simplify_line(run.summary);
            h->other = std::move(run.result.mesh);
            char pct[32];
            std::snprintf(pct, sizeof pct, "%g%%", ratio * 100);
            s.other = method + " " + pct + " of " + s.base;
            h->out = engine::compare_meshes(reg_, base, h->other, s, progress);
            h->base_name = s.base;
            h->other_name = s.other;
            return [this, h, path = s.base, base = std::move(base)]() mutable {
                if (loaded_base_path_ != path) {
                    loaded_base_ = std::make_shared<const TriangleMesh>(std::move(base));
                    loaded_base_path_ = path;
                }
                finish_result(h, h->other_name);
            };
        });
}

void App::finish_result(std::shared_ptr<CompareOutputHolder> h, const std::string& name)
{
    results_.push_back({name, h});
    select_result(results_.size() - 1);
    std::string msg = "done: " + name + " (" + std::to_string(h->out.base.n_faces()) + " / " +
                      std::to_string(h->other.n_faces()) + " faces)";
    if (!h->simplify_line.empty()) {
        msg += "; " + h->simplify_line;
    }
    set_status(msg);
}

void App::select_result(std::size_t i)
{
    current_ = i;
    pick_.reset();
    const auto& fields = results_[i].holder->out.vertex_fields;
    if (std::none_of(fields.begin(), fields.end(),
                     [&](const ScalarField& f) { return f.name == field_name_; })) {
        field_name_ = fields.empty() ? "" : fields.front().name;
    }
    remap_ = true;
}

const ScalarField* App::current_field() const
{
    if (results_.empty()) {
        return nullptr;
    }
    for (const auto& f : results_[current_].holder->out.vertex_fields) {
        if (f.name == field_name_) {
            return &f;
        }
    }
    return nullptr;
}

const ComponentInfo& App::active_mapping() const
{
    if (layout_ == Layout::Overlay) {
        return reg_.find(ComponentKind::Mapping, "overlay");
    }
    const ScalarField* f = current_field();
    return engine::choose_mapping(reg_, mapping_id_, f ? f->kind : FieldKind::Magnitude);
}

Aabb App::scene_box() const
{
    if (results_.empty()) {
        return {{-1, -1, -1}, {1, 1, 1}};
    }
    const auto& h = *results_[current_].holder;
    return render::box_union(bounding_box(h.out.base), bounding_box(h.other));
}

//! Uploads what changed and runs the mapping, on the UI thread (GL). It may run while the worker
//! computes: the job owns copies of its inputs, results_ changes only here, and the registry
//! creates each plugin instance once under a std::once_flag.
void App::remap()
{
    remap_ = false;
    ++scene_version_;
    const auto t0 = std::chrono::steady_clock::now();
    if (results_.empty()) {
        return;
    }
    const auto& h = *results_[current_].holder;
    try {
        if (uploaded_base_ != &h.out.base) {
            gpu_base_ = std::make_unique<GpuMesh>(h.out.base, h.out.base.colors);
            gpu_diff_ = std::make_unique<GpuMesh>(h.out.base);
            uploaded_base_ = &h.out.base;
        }
        if (uploaded_other_ != &h.other) {
            gpu_other_ = std::make_unique<GpuMesh>(h.other, h.other.colors);
            uploaded_other_ = &h.other;
        }
        const ScalarField* f = current_field();
        gpu_extra_.reset();
        mapped_ = MappingOutput{};
        if (!f) {
            gpu_diff_->set_colors(std::vector<Rgba>(h.out.base.n_vertices(), neutral));
            return;
        }
        const ComponentInfo& info = active_mapping();
        MappingInput in{h.out.base, *f};
        in.other = &h.other;
        mapped_ = engine::apply_mapping(reg_, info, editors_.at(info.id).overrides(), in);
        map_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count();
        if (!mapped_.geometry.faces.empty()) {
            gpu_extra_ = std::make_unique<GpuMesh>(mapped_.geometry, mapped_.geometry.colors);
        }
        gpu_diff_->set_offset(mapped_.mesh_offset);
        // The report's own histogram of the field (the Stats of the run), not a second count.
        const auto& fields = h.out.vertex_fields;
        const std::size_t index = static_cast<std::size_t>(f - fields.data());
        histogram_ = index < h.out.vertex_stats.size() && h.out.vertex_stats[index]
                         ? h.out.vertex_stats[index]->histogram
                         : Histogram{};
        if (mapped_.reveal.empty()) {
            playing_ = false;
            anim_t_ = 1;
        } else if (options_.time >= 0) {
            anim_t_ = options_.time;
            options_.time = -1;
        }
        recolour_ = true;
    } catch (const std::exception& e) {
        set_error(e.what());
        mapped_ = MappingOutput{};
        if (gpu_diff_) {
            gpu_diff_->set_colors(std::vector<Rgba>(h.out.base.n_vertices(), neutral));
        }
    }
}

//! New colours only (opacity, animation time): the geometry stays on the GPU.
void App::recolour()
{
    recolour_ = false;
    ++scene_version_;
    if (!gpu_diff_ || mapped_.colors.empty()) {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Rgba> c = mapped_.colors;
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (!mapped_.reveal.empty() && mapped_.reveal[i] > anim_t_) {
            c[i] = neutral;
        }
        c[i].a *= opacity_;
    }
    gpu_diff_->set_colors(c);
    glFinish();
    recolour_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::layout_views(float w, float h)
{
    const float x0 = panel_width, y0 = 0;
    const float title = ImGui::GetFrameHeight();
    std::vector<std::pair<ViewKind, ImVec4>> want;
    const float vw = w - x0, vh = h - y0;
    if (layout_ == Layout::SideBySide) {
        const float cw = std::floor(vw / 3);
        want = {{ViewKind::Base, {x0, y0, cw, vh}},
                {ViewKind::Other, {x0 + cw, y0, cw, vh}},
                {ViewKind::Difference, {x0 + 2 * cw, y0, vw - 2 * cw, vh}}};
    } else {
        want = {{ViewKind::Difference, {x0, y0, vw, vh}}};
    }
    if (views_.size() != want.size()) {
        views_.clear();
        views_.reserve(want.size());
        for (std::size_t i = 0; i < want.size(); ++i) {
            views_.push_back(ViewSlot{want[i].first, 0, 0, 0, 0});
        }
    }
    for (std::size_t i = 0; i < want.size(); ++i) {
        auto& v = views_[i];
        v.kind = want[i].first;
        v.x = want[i].second.x;
        v.y = want[i].second.y + title;
        v.w = std::max(want[i].second.z, 16.0f);
        v.h = std::max(want[i].second.w - title, 16.0f);
    }
}

void App::render_views()
{
    // Software GL (llvmpipe) takes seconds for a 1M-triangle view: draw only what changed.
    std::ostringstream key;
    key.precision(17);
    key << orbit_.azimuth << ' ' << orbit_.elevation << ' ' << orbit_.zoom << ' ' << orbit_.pan.x
        << ' ' << orbit_.pan.y << ' ' << orbit_.pan.z << ' ' << int(shading_) << ' ' << int(layout_)
        << ' ' << scene_version_;
    for (const auto& v : views_) {
        key << ' ' << int(v.kind) << ' ' << v.w << ' ' << v.h;
    }
    if (key.str() == drawn_key_) {
        return;
    }
    drawn_key_ = key.str();
    drew_views_ = true;
    const auto t0 = std::chrono::steady_clock::now();
    const Aabb box = scene_box();
    render::DrawStyle style;
    style.shading = shading_;
    style.background = {0.97f, 0.97f, 0.97f, 1};
    for (auto& v : views_) {
        const int w = int(v.w), h = int(v.h);
        v.target->resize(w, h);
        v.target->bind();
        std::vector<const GpuMesh*> meshes;
        if (!results_.empty() && gpu_base_) {
            switch (v.kind) {
                case ViewKind::Base:
                    meshes = {gpu_base_.get()};
                    break;
                case ViewKind::Other:
                    meshes = {gpu_other_.get()};
                    break;
                case ViewKind::Difference:
                    meshes = {gpu_diff_.get()};
                    if (gpu_extra_) {
                        meshes.push_back(gpu_extra_.get());
                    }
                    break;
            }
        }
        const ViewCamera cam = orbit_camera(box, orbit_, double(w) / h);
        renderer_->draw(meshes, cam.camera, style, w, h);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glFinish();
    render_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::pick(const ViewSlot& v, double px, double py)
{
    if (results_.empty()) {
        return;
    }
    const auto& h = *results_[current_].holder;
    const ViewCamera cam = orbit_camera(scene_box(), orbit_, double(v.w) / v.h);
    const Ray ray = pixel_ray(cam, px, py, int(v.w), int(v.h));
    const bool on_base = v.kind != ViewKind::Other;
    const TriangleMesh& mesh = on_base ? h.out.base : h.other;
    const Vec3 offset = v.kind == ViewKind::Difference ? mapped_.mesh_offset : Vec3{0, 0, 0};
    const auto hit = pick_vertex(mesh, ray, offset);
    if (!hit) {
        pick_.reset();
        return;
    }
    PickInfo p;
    p.on_base = on_base;
    p.vertex = hit->vertex;
    p.position = mesh.positions[hit->vertex];
    // The comparison pair of a vertex is its closest point on the other surface (paper §3).
    auto& bvh = on_base ? h.other_bvh : h.base_bvh;
    if (!bvh) {
        bvh = std::make_unique<TriangleBvh>(on_base ? h.other : h.out.base);
    }
    p.partner = bvh->closest(p.position);
    p.partner_point = p.partner.point(bvh->mesh());
    pick_ = p;
    std::ostringstream line;
    line.precision(9);
    line << "inspect: " << (on_base ? "BASE" : "OTHER") << " vertex " << p.vertex
         << ", pair distance " << p.partner.distance;
    if (on_base) {
        for (const auto& f : h.out.vertex_fields) {
            line << ", " << f.name << " " << f.values[p.vertex];
        }
    }
    set_status(line.str());
}

void App::handle_view_input(ViewSlot& v)
{
    ImGuiIO& io = ImGui::GetIO();
    if (!ImGui::IsItemHovered()) {
        return;
    }
    const ViewCamera cam = orbit_camera(scene_box(), orbit_, double(v.w) / v.h);
    if (io.MouseWheel != 0) {
        zoom_wheel(orbit_, io.MouseWheel);
    }
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
        press_pos_ = io.MousePos;
        dragging_ = false;
    }
    const ImVec2 d = io.MouseDelta;
    const bool pan = ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
                     ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
                     (ImGui::IsMouseDown(ImGuiMouseButton_Left) && io.KeyShift);
    if ((d.x != 0 || d.y != 0) && (pan || ImGui::IsMouseDown(ImGuiMouseButton_Left))) {
        if (std::abs(io.MousePos.x - press_pos_.x) + std::abs(io.MousePos.y - press_pos_.y) > 3) {
            dragging_ = true;
        }
        if (dragging_) {
            if (pan) {
                pan_drag(orbit_, cam, d.x, d.y, int(v.h));
            } else {
                orbit_drag(orbit_, d.x, d.y);
            }
        }
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && !dragging_) {
        pick(v, io.MousePos.x - v.x, io.MousePos.y - v.y);
    }
}

void App::draw_views()
{
    const char* names[] = {"BASE", "OTHER", "Difference"};
    for (std::size_t i = 0; i < views_.size(); ++i) {
        ViewSlot& v = views_[i];
        const float title = ImGui::GetFrameHeight();
        ImGui::SetNextWindowPos(ImVec2(v.x, v.y - title));
        ImGui::SetNextWindowSize(ImVec2(v.w, v.h + title));
        std::string caption = names[int(v.kind)];
        if (!results_.empty()) {
            const auto& h = *results_[current_].holder;
            if (v.kind == ViewKind::Base) {
                caption += ": " + h.base_name;
            } else if (v.kind == ViewKind::Other) {
                caption += ": " + h.other_name;
            } else {
                caption = (layout_ == Layout::Overlay ? "Overlay (mapping.overlay)"
                                                      : field_name_ + " on BASE");
            }
        }
        caption += "###view" + std::to_string(i);
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
        ImGui::Begin(caption.c_str(), nullptr,
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar |
                         ImGuiWindowFlags_NoBringToFrontOnFocus);
        ImGui::Image(
            reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(v.target->texture())),
            ImVec2(v.w, v.h), ImVec2(0, 1), ImVec2(1, 0));
        handle_view_input(v);
        if (pick_ && !results_.empty()) {
            const ViewCamera cam = orbit_camera(scene_box(), orbit_, double(v.w) / v.h);
            Vec3 p = pick_->position;
            if (v.kind == ViewKind::Other && pick_->on_base) {
                p = pick_->partner_point;
            } else if (v.kind != ViewKind::Other && !pick_->on_base) {
                p = pick_->partner_point;
            }
            if (v.kind == ViewKind::Difference) {
                p = p + mapped_.mesh_offset;
            }
            const Vec3 ndc = render::project_ndc(cam.camera, p);
            if (std::abs(ndc.z) <= 1) {
                const ImVec2 c(v.x + float((ndc.x + 1) / 2 * v.w),
                               v.y + float((1 - ndc.y) / 2 * v.h));
                ImGui::GetWindowDrawList()->AddCircle(c, 6, IM_COL32(0, 0, 0, 255), 16, 2.5f);
                ImGui::GetWindowDrawList()->AddCircle(c, 8, IM_COL32(255, 255, 255, 255), 16, 1.5f);
            }
        }
        if (worker_.busy()) {
            ImGui::SetCursorPos(ImVec2(10, title + 10));
            ImGui::TextColored(ImVec4(0.2f, 0.2f, 0.2f, 1), "working...");
        }
        ImGui::End();
        ImGui::PopStyleVar();
    }
}

bool App::draw_editor(ParamEditor& ed)
{
    bool changed = false;
    ImGui::PushID(ed.id().c_str());
    const bool any_advanced = std::any_of(ed.widgets().begin(), ed.widgets().end(),
                                          [](const WidgetDesc& w) { return w.advanced; });
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            if (!any_advanced || !ImGui::TreeNode("Advanced")) {
                break;
            }
        }
        for (const WidgetDesc& w : ed.widgets()) {
            if (w.advanced != (pass == 1)) {
                continue;
            }
            const char* label = w.label.c_str();
            ImGui::PushID(w.key.c_str());
            try {
                const ParamValue& value = ed.value(w.key);
                switch (w.kind) {
                    case WidgetKind::Checkbox: {
                        bool b = std::get<bool>(value);
                        if (ImGui::Checkbox(label, &b)) {
                            ed.set(w.key, b);
                            changed = true;
                        }
                        break;
                    }
                    case WidgetKind::SliderInt:
                    case WidgetKind::InputInt: {
                        auto n = static_cast<std::int64_t>(as_double(value));
                        const auto lo = static_cast<std::int64_t>(w.min);
                        const auto hi = static_cast<std::int64_t>(w.max);
                        const bool edited =
                            w.kind == WidgetKind::SliderInt
                                ? ImGui::SliderScalar(label, ImGuiDataType_S64, &n, &lo, &hi)
                                : ImGui::InputScalar(label, ImGuiDataType_S64, &n);
                        if (edited) {
                            ed.set(w.key, n);
                            changed = true;
                        }
                        break;
                    }
                    case WidgetKind::SliderDouble:
                    case WidgetKind::InputDouble: {
                        double x = as_double(value);
                        const bool edited =
                            w.kind == WidgetKind::SliderDouble
                                ? ImGui::SliderScalar(
                                      label, ImGuiDataType_Double, &x, &w.min, &w.max, "%.6g",
                                      w.logarithmic ? ImGuiSliderFlags_Logarithmic : 0)
                                : ImGui::DragScalar(label, ImGuiDataType_Double, &x,
                                                    std::max(1e-6, 0.01 * std::abs(x)), nullptr,
                                                    nullptr, "%.6g");
                        if (edited) {
                            ed.set(w.key, x);
                            changed = true;
                        }
                        break;
                    }
                    case WidgetKind::TextInput: {
                        const std::string slot = ed.id() + "." + w.key;
                        auto it = text_edits_.find(slot);
                        if (it == text_edits_.end()) {
                            it = text_edits_.emplace(slot, ed.text(w.key)).first;
                        }
                        ImGui::InputText(label, &it->second);
                        if (ImGui::IsItemDeactivatedAfterEdit()) {
                            const std::string typed = it->second;
                            text_edits_.erase(it);
                            ed.set_text(w.key, typed);
                            changed = true;
                        }
                        break;
                    }
                    case WidgetKind::Combo: {
                        const std::string cur = ed.text(w.key);
                        if (ImGui::BeginCombo(label, cur.c_str())) {
                            for (const auto& c : w.choices) {
                                if (ImGui::Selectable(c.c_str(), c == cur)) {
                                    ed.set_text(w.key, c);
                                    changed = true;
                                }
                            }
                            ImGui::EndCombo();
                        }
                        break;
                    }
                }
            } catch (const std::exception& e) {
                set_error(e.what());
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", w.tooltip.c_str());
            }
            ImGui::PopID();
        }
        if (pass == 1) {
            ImGui::TreePop();
        }
    }
    if (!ed.widgets().empty() && ImGui::SmallButton("Defaults")) {
        ed.reset();
        changed = true;
    }
    ImGui::PopID();
    return changed;
}

void App::draw_numbers()
{
    const auto rows = numbers_model(results_[current_].holder->out.report);
    if (!ImGui::BeginTable("numbers", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        return;
    }
    std::string metric;
    for (const NumberRow& r : rows) {
        if (r.metric != metric) {
            metric = r.metric;
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", metric.c_str());
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r.label.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r.value.c_str());
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", r.unit.c_str());
    }
    ImGui::EndTable();
}

void App::draw_color_bar()
{
    const ScalarField* f = current_field();
    if (!f || mapped_.ramp.empty()) {
        return;
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float w = ImGui::GetContentRegionAvail().x;
    // Colour bar: the mapping's ramp from range.lo (left) to range.hi (right).
    ImVec2 p = ImGui::GetCursorScreenPos();
    const float bar_h = 18;
    const std::size_t n = mapped_.ramp.size();
    for (std::size_t i = 0; i < n; ++i) {
        const float x0 = p.x + w * float(i) / float(n), x1 = p.x + w * float(i + 1) / float(n);
        dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 0.5f, p.y + bar_h),
                          to_imgui(mapped_.ramp[i]));
    }
    dl->AddRect(p, ImVec2(p.x + w, p.y + bar_h), IM_COL32(60, 60, 60, 255));
    ImGui::Dummy(ImVec2(w, bar_h));
    ImGui::Text("%.4g", mapped_.range.lo);
    ImGui::SameLine(w * 0.5f - 20);
    ImGui::Text("%s%s%s", f->name.c_str(), f->unit.empty() ? "" : " / ", f->unit.c_str());
    char hi[32];
    std::snprintf(hi, sizeof hi, "%.4g", mapped_.range.hi);
    ImGui::SameLine(w - ImGui::CalcTextSize(hi).x);
    ImGui::TextUnformatted(hi);
    // The report's histogram of the field (its data range), each bin in the colour of its
    // middle value on the mapped range.
    const std::vector<std::size_t>& counts = histogram_.counts;
    const int bins = int(counts.size());
    if (bins == 0 || histogram_.edges.size() != counts.size() + 1) {
        return;
    }
    auto ramp_position = [&](int b) {
        const double mid = 0.5 * (histogram_.edges[b] + histogram_.edges[b + 1]);
        const double lo = mapped_.range.lo, top = mapped_.range.hi;
        return top > lo ? std::clamp((mid - lo) / (top - lo), 0.0, 1.0) : 0.5;
    };
    const std::size_t top = *std::max_element(counts.begin(), counts.end());
    p = ImGui::GetCursorScreenPos();
    const float hist_h = 70;
    dl->AddRectFilled(p, ImVec2(p.x + w, p.y + hist_h), IM_COL32(250, 250, 250, 255));
    for (int b = 0; b < bins; ++b) {
        const float bh = top ? hist_h * float(counts[b]) / float(top) : 0;
        const float x0 = p.x + w * float(b) / bins, x1 = p.x + w * float(b + 1) / bins;
        dl->AddRectFilled(ImVec2(x0, p.y + hist_h - bh), ImVec2(x1 - 1, p.y + hist_h),
                          to_imgui(ramp_at(mapped_.ramp, ramp_position(b))));
    }
    dl->AddRect(p, ImVec2(p.x + w, p.y + hist_h), IM_COL32(60, 60, 60, 255));
    ImGui::Dummy(ImVec2(w, hist_h));
    for (const auto& e : mapped_.legend) {
        ImGui::ColorButton(e.label.c_str(), ImVec4(e.color.r, e.color.g, e.color.b, 1),
                           ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        ImGui::SameLine();
        ImGui::TextWrapped("%s", e.label.c_str());
    }
}

void App::export_file(const std::string& what, const std::string& path)
{
    try {
        if (results_.empty()) {
            throw InvalidInputError("nothing to export yet: compute a comparison first");
        }
        const auto& r = results_[current_].holder->out;
        // The same calls as `meshdiff compare --report/--csv/--fields`, byte for byte.
        if (what == "report") {
            write_file_atomic(path, engine::to_json(r.report).dump(2) + "\n");
        } else if (what == "csv") {
            write_file_atomic(path, engine::fields_csv(r.base, r.vertex_fields));
        } else {
            TriangleMesh m = r.base;
            for (const auto& f : r.vertex_fields) {
                m.set_vertex_field(f.name, f.values);
            }
            for (const auto& f : r.face_fields) {
                m.set_face_field(f.name, f.values);
            }
            save_mesh(reg_, m, path, all_overrides());
        }
        set_status("wrote " + path);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
}

void App::draw_inspect()
{
    if (!pick_ || results_.empty()) {
        return;
    }
    const auto& h = *results_[current_].holder;
    const PickInfo& p = *pick_;
    ImGui::SetNextWindowPos(ImVec2(panel_width + 8, ImGui::GetIO().DisplaySize.y - 8), 0,
                            ImVec2(0, 1));
    ImGui::SetNextWindowBgAlpha(0.9f);
    bool open = true;
    ImGui::Begin("Inspect", &open,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("%s vertex %u at (%.5g, %.5g, %.5g)", p.on_base ? "BASE" : "OTHER", p.vertex,
                p.position.x, p.position.y, p.position.z);
    ImGui::Text("pair on %s: (%.5g, %.5g, %.5g), face %u", p.on_base ? "OTHER" : "BASE",
                p.partner_point.x, p.partner_point.y, p.partner_point.z, p.partner.face);
    ImGui::Text("|pair - vertex| = %.6g", p.partner.distance);
    if (p.on_base) {
        for (const auto& f : h.out.vertex_fields) {
            ImGui::Text("%s = %.6g %s", f.name.c_str(), f.values[p.vertex], f.unit.c_str());
        }
    }
    ImGui::End();
    if (!open) {
        pick_.reset();
    }
}

void App::draw_panel()
{
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(panel_width, io.DisplaySize.y));
    ImGui::Begin("meshdiff", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    const bool busy = worker_.busy();
    ImGui::PushItemWidth(panel_width * 0.52f);
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.05f, 0.05f, 1));
        ImGui::TextWrapped("Error: %s", error_.c_str());
        ImGui::PopStyleColor();
        if (ImGui::SmallButton("Dismiss")) {
            error_.clear();
        }
    }
    ImGui::TextWrapped("%s", status_.c_str());
    if (busy) {
        const auto [fraction, stage] = worker_.state();
        ImGui::ProgressBar(float(fraction), ImVec2(-80, 0), stage.c_str());
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            worker_.cancel();
        }
    }
    ImGui::Separator();
    if (ImGui::CollapsingHeader("Meshes", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::InputText("BASE", &base_path_);
        ImGui::InputText("OTHER", &other_path_);
        ImGui::BeginDisabled(busy);
        if (ImGui::Button("Compare")) {
            request_compare();
        }
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::TextDisabled("(or drop two files here)");
        if (!results_.empty()) {
            std::vector<const char*> names;
            for (const auto& r : results_) {
                names.push_back(r.name.c_str());
            }
            int cur = int(current_);
            if (ImGui::Combo("Result", &cur, names.data(), int(names.size()))) {
                select_result(std::size_t(cur));
            }
        }
    }
    if (ImGui::CollapsingHeader("Metrics", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Checkbox("Both directions", &both_directions_);
        for (auto& [id, on] : metric_on_) {
            ImGui::PushID(id.c_str());
            ImGui::Checkbox("##on", &on);
            ImGui::SameLine();
            if (ImGui::TreeNode(id.c_str())) {
                if (ImGui::IsItemHovered()) {
                    ImGui::SetTooltip("%s",
                                      reg_.find(ComponentKind::Metric, id).description.c_str());
                }
                draw_editor(editors_.at(id));
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("Numbers", ImGuiTreeNodeFlags_DefaultOpen) && !results_.empty()) {
        draw_numbers();
    }
    if (ImGui::CollapsingHeader("Simplify BASE")) {
        if (ImGui::BeginCombo("Simplifier", simplifier_id_.c_str())) {
            for (const ComponentInfo* c : reg_.components(ComponentKind::Simplifier)) {
                if (ImGui::Selectable(c->id.c_str(), c->id == simplifier_id_)) {
                    simplifier_id_ = c->id;
                }
            }
            ImGui::EndCombo();
        }
        const double lo = 0.001, hi = 1;
        ImGui::SliderScalar("Target ratio", ImGuiDataType_Double, &simplify_ratio_, &lo, &hi,
                            "%.4g", ImGuiSliderFlags_Logarithmic);
        if (editors_.count(simplifier_id_)) {
            draw_editor(editors_.at(simplifier_id_));
        }
        ImGui::BeginDisabled(busy || simplifier_id_.empty());
        if (ImGui::Button("Simplify -> OTHER and compare")) {
            request_simplify();
        }
        ImGui::EndDisabled();
    }
    if (ImGui::CollapsingHeader("Mapping", ImGuiTreeNodeFlags_DefaultOpen) && !results_.empty()) {
        const auto& fields = results_[current_].holder->out.vertex_fields;
        if (ImGui::BeginCombo("Field", field_name_.c_str())) {
            for (const auto& f : fields) {
                if (ImGui::Selectable(f.name.c_str(), f.name == field_name_)) {
                    field_name_ = f.name;
                    remap_ = true;
                }
                if (ImGui::IsItemHovered()) {
                    ImGui::SetTooltip("%s", f.label.c_str());
                }
            }
            ImGui::EndCombo();
        }
        std::string shown = mapping_id_.empty() ? "auto (rainbow / coolwarm)" : mapping_id_;
        if (ImGui::BeginCombo("Mapping", shown.c_str())) {
            if (ImGui::Selectable("auto (rainbow / coolwarm)", mapping_id_.empty())) {
                mapping_id_.clear();
                remap_ = true;
            }
            for (const ComponentInfo* c : reg_.components(ComponentKind::Mapping)) {
                if (ImGui::Selectable(c->id.c_str(), c->id == mapping_id_)) {
                    mapping_id_ = c->id;
                    remap_ = true;
                }
                if (ImGui::IsItemHovered()) {
                    ImGui::SetTooltip("%s", c->description.c_str());
                }
            }
            ImGui::EndCombo();
        }
        try {
            const ComponentInfo& info = active_mapping();
            ImGui::TextDisabled("%s", info.id.c_str());
            if (draw_editor(editors_.at(info.id))) {
                remap_ = true;
            }
        } catch (const std::exception& e) {
            ImGui::TextWrapped("%s", e.what());
        }
        if (ImGui::SliderFloat("Opacity", &opacity_, 0.05f, 1.0f)) {
            recolour_ = true;
        }
        if (!mapped_.reveal.empty()) {
            if (ImGui::Button(playing_ ? "Pause" : "Play")) {
                playing_ = !playing_;
                if (playing_ && anim_t_ >= 1) {
                    anim_t_ = 0;
                }
            }
            ImGui::SameLine();
            float t = float(anim_t_);
            if (ImGui::SliderFloat("t", &t, 0, 1)) {
                anim_t_ = t;
                recolour_ = true;
            }
        }
        draw_color_bar();
    }
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
        int layout = int(layout_);
        const bool has_overlay = reg_.try_find(ComponentKind::Mapping, "overlay") != nullptr;
        bool changed = ImGui::RadioButton("Side by side", &layout, int(Layout::SideBySide));
        if (has_overlay) {
            ImGui::SameLine();
            changed |= ImGui::RadioButton("Overlay", &layout, int(Layout::Overlay));
        }
        ImGui::SameLine();
        changed |= ImGui::RadioButton("Single", &layout, int(Layout::Single));
        if (changed) {
            layout_ = Layout(layout);
            remap_ = true;
        }
        const char* shadings[] = {"flat", "smooth", "wireframe", "wireframe-shaded"};
        if (ImGui::BeginCombo("Shading", shading_name_.c_str())) {
            for (const char* s : shadings) {
                if (ImGui::Selectable(s, shading_name_ == s)) {
                    shading_name_ = s;
                    shading_ = render::parse_shading(s);
                }
            }
            ImGui::EndCombo();
        }
        if (ImGui::Button("Reset view")) {
            orbit_ = Orbit{};
        }
        ImGui::SameLine();
        if (ImGui::Button("Fit")) {
            orbit_.zoom = 1;
            orbit_.pan = {0, 0, 0};
        }
        ImGui::SameLine();
        ImGui::Text("az %.0f el %.0f zoom %.2f", orbit_.azimuth, orbit_.elevation, orbit_.zoom);
    }
    if (ImGui::CollapsingHeader("Files")) {
        ImGui::InputText("##session", &session_path_);
        ImGui::SameLine();
        if (ImGui::Button("Save session")) {
            try {
                save_session(session_path_, current_session());
                set_status("wrote " + session_path_);
            } catch (const std::exception& e) {
                set_error(e.what());
            }
        }
        ImGui::SameLine();
        ImGui::BeginDisabled(busy);
        if (ImGui::Button("Load")) {
            try {
                apply_session(load_session(session_path_));
                request_compare();
            } catch (const std::exception& e) {
                set_error(e.what());
            }
        }
        ImGui::EndDisabled();
        ImGui::InputText("##report", &report_path_);
        ImGui::SameLine();
        if (ImGui::Button("Export report")) {
            export_file("report", report_path_);
        }
        ImGui::InputText("##csv", &csv_path_);
        ImGui::SameLine();
        if (ImGui::Button("Export CSV")) {
            export_file("csv", csv_path_);
        }
        ImGui::InputText("##ply", &ply_path_);
        ImGui::SameLine();
        if (ImGui::Button("Export fields PLY")) {
            export_file("ply", ply_path_);
        }
        ImGui::InputText("##shots", &shot_dir_);
        ImGui::SameLine();
        if (ImGui::Button("Save view PNGs")) {
            save_views(shot_dir_);
        }
    }
    ImGui::Separator();
    ImGui::TextDisabled("drag: orbit  right/shift-drag: pan  wheel: zoom  click: inspect");
    ImGui::TextDisabled("keys: R reset  F fit  1/2/3 layout  Space play/pause");
    ImGui::PopItemWidth();
    ImGui::End();
}

void App::save_views(const std::string& dir)
{
    try {
        const char* stems[] = {"view_base", "view_other", "view_difference"};
        for (const auto& v : views_) {
            const auto path =
                std::filesystem::path(dir) / (std::string(stems[int(v.kind)]) + ".png");
            v.target->read().write_png(path);
        }
        set_status("wrote the view PNGs to " + dir);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
}

void App::drop(const std::vector<std::string>& paths)
{
    if (paths.size() >= 2) {
        base_path_ = paths[0];
        other_path_ = paths[1];
    } else if (paths.size() == 1) {
        (base_path_.empty() ? base_path_ : other_path_) = paths[0];
    }
    if (!base_path_.empty() && !other_path_.empty()) {
        request_compare();
    }
}

void App::frame()
{
    std::function<void()> finish;
    std::string job_error;
    if (worker_.collect(finish, job_error)) {
        if (job_error == Worker::cancelled_text) {
            set_status(worker_.name() + " cancelled");
        } else if (!job_error.empty()) {
            status_ = worker_.name() + " failed";
            set_error(worker_.name() + ": " + job_error);
        } else if (finish) {
            finish();
        }
    }
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last_frame_).count();
    last_frame_ = now;
    if (prev_plain_) {
        plain_ms_ += 1000 * dt;
        ++plain_frames_;
    }
    drew_views_ = false;
    if (playing_) {
        anim_t_ += dt / anim_seconds_;
        if (anim_t_ >= 1) {
            anim_t_ = 1;
            playing_ = false;
        }
        recolour_ = true;
    }
    if (remap_) {
        remap();
    }
    if (recolour_) {
        recolour();
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput) {
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) {
            playing_ = !playing_ && !mapped_.reveal.empty();
            if (playing_ && anim_t_ >= 1) {
                anim_t_ = 0;
            }
        }
        if (ImGui::IsKeyPressed('R')) {
            orbit_ = Orbit{};
        }
        if (ImGui::IsKeyPressed('F')) {
            orbit_.zoom = 1;
            orbit_.pan = {0, 0, 0};
        }
        for (int k = 0; k < 3; ++k) {
            if (ImGui::IsKeyPressed('1' + k)) {
                layout_ = Layout(k);
                remap_ = true;
            }
        }
    }
    layout_views(io.DisplaySize.x, io.DisplaySize.y);
    draw_views();
    draw_panel();
    draw_inspect();
    ImGui::Render();

    try {
        render_views();
    } catch (const std::exception& e) {
        set_error(e.what());
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0.45f, 0.45f, 0.45f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (options_.cancel_after >= 0 && worker_.busy() &&
        std::chrono::duration<double>(now - start_).count() > options_.cancel_after) {
        options_.cancel_after = -1;
        if (!options_.screenshot.empty()) {
            // The window as it was while working (progress bar and Cancel button), for scripts.
            auto busy = std::filesystem::path(options_.screenshot);
            busy.replace_filename(busy.stem().string() + "_busy.png");
            try {
                read_window(fw, fh).write_png(busy);
            } catch (const std::exception& e) {
                set_error(e.what());
            }
        }
        set_status("cancel requested");
        worker_.cancel();
    }
    const bool idle = !worker_.busy() && !remap_;
    if (idle && !results_.empty() && !exported_) {
        exported_ = true;
        if (!options_.report.empty()) {
            export_file("report", options_.report);
        }
        if (!options_.csv.empty()) {
            export_file("csv", options_.csv);
        }
        if (!options_.fields.empty()) {
            export_file("ply", options_.fields);
        }
        if (!options_.save_views.empty()) {
            save_views(options_.save_views);
        }
        if (!options_.save_session.empty()) {
            try {
                save_session(options_.save_session, current_session());
                set_status("wrote " + options_.save_session);
            } catch (const std::exception& e) {
                set_error(e.what());
            }
        }
    }
    if (idle && !results_.empty() && options_.inspect_x >= 0) {
        for (const auto& v : views_) {
            const double px = options_.inspect_x - v.x, py = options_.inspect_y - v.y;
            if (px >= 0 && py >= 0 && px < v.w && py < v.h) {
                pick(v, px, py);
            }
        }
        options_.inspect_x = -1;
        idle_frames_ = 0;
    }
    idle_frames_ = idle ? idle_frames_ + 1 : 0;
    prev_plain_ = idle && !drew_views_;
    if (!options_.screenshot.empty()) {
        // Wait for the computations (with a ceiling, so a hung plugin cannot hang a test).
        const double waited = std::chrono::duration<double>(now - start_).count();
        if (idle_frames_ >= options_.frames || waited > 300) {
            try {
                read_window(fw, fh).write_png(options_.screenshot);
                std::ostringstream line;
                line.precision(4);
                line << "screenshot " << options_.screenshot << " (" << idle_frames_
                     << " idle frames; " << plain_ms_ / std::max(1, plain_frames_)
                     << " ms per frame without view changes; last view drawing " << render_ms_
                     << " ms, last mapping " << map_ms_ << " ms, last recolour " << recolour_ms_
                     << " ms)";
                set_status(line.str());
            } catch (const std::exception& e) {
                set_error(e.what());
            }
            done_ = true;
        }
    }
    glfwSwapBuffers(window_);
}

}  // namespace

int run_app(const AppOptions& options)
{
    glfwSetErrorCallback([](int code, const char* text) {
        std::cerr << "meshdiff-gui: GLFW error " << code << ": " << text << "\n";
    });
    if (!glfwInit()) {
        std::cerr << "meshdiff-gui: error: no display (GLFW could not start)\n";
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    GLFWwindow* window =
        glfwCreateWindow(options.width, options.height, "meshdiff-gui", nullptr, nullptr);
    if (!window) {
        std::cerr << "meshdiff-gui: error: no OpenGL 3.3 core window\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.screenshot.empty() ? 1 : 0);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    int rc = 0;
    {
        std::unique_ptr<App> app;
        try {
            app = std::make_unique<App>(options, window);
        } catch (const std::exception& e) {
            std::cerr << "meshdiff-gui: error: " << e.what() << "\n";
            rc = 1;
        }
        if (app) {
            glfwSetWindowUserPointer(window, app.get());
            glfwSetDropCallback(window, [](GLFWwindow* w, int n, const char** paths) {
                auto* a = static_cast<App*>(glfwGetWindowUserPointer(w));
                a->drop(std::vector<std::string>(paths, paths + n));
            });
            while (!glfwWindowShouldClose(window) && !app->done()) {
                // Idle, wait for input (a software GL would otherwise spin a core at 60 Hz);
                // the timeout keeps the progress bar moving during a computation.
                if (app->waiting()) {
                    glfwWaitEventsTimeout(0.25);
                } else {
                    glfwPollEvents();
                }
                app->frame();
            }
        }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return rc;
}

}  // namespace meshdiff::gui

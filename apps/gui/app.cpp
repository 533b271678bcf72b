// SPDX-License-Identifier: MIT
// The App: start-up, sessions, compare and simplify jobs, and mapping the field.
#include "app_state.h"

namespace meshdiff::gui {

App::App(const AppOptions& o, GLFWwindow* window, const app::AppLog* log)
    : window_(window), options_(o), log_(log)
{
    std::vector<std::filesystem::path> extra(o.plugin_dirs.begin(), o.plugin_dirs.end());
    reg_.load_default_folders(extra);
    for (const auto& e : reg_.load_errors()) {
        log_message(LogLevel::Warn, "plugin " + e.path + ": " + e.reason);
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
    s.metrics = o.metrics;
    if (s.metrics.empty()) {
        try {
            s.metrics = engine::interactive_default_metrics(reg_, o.overrides);
        } catch (const Error& e) {
            // A bad `--set` for a metric: the first comparison reports it in the status line.
            log_message(LogLevel::Warn, e.what());
        }
    }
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
    failed_ = failed_ || !options_.screenshot.empty();
    if (log_) {
        log_message(LogLevel::Error, message);  // the stream shows it, and the Log panel
    } else {
        std::cout << "meshdiff-gui: error: " << message << std::endl;
    }
}

void App::set_status(const std::string& message)
{
    status_ = message;
    std::cout << "meshdiff-gui: " << message << std::endl;
    log_message(LogLevel::Info, message);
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
        std::shared_ptr<const TriangleMesh> base =
            cached ? cached
                   : std::make_shared<const TriangleMesh>(
                         load_mesh(reg_, s.base, s.overrides, progress));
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
                loaded_base_ = h->out.base;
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
            std::shared_ptr<const TriangleMesh> base =
                cached ? cached
                       : std::make_shared<const TriangleMesh>(
                             load_mesh(reg_, s.base, s.overrides, progress));
            engine::TargetSpec target;
            target.kind = SimplifyTarget::Kind::Ratio;
            target.value = ratio;
            engine::SimplifyRun run =
                engine::run_simplify(reg_, *base, s.base, method, target, s.overrides, progress);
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
                    loaded_base_ = std::move(base);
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
    std::string msg = "done: " + name + " (" + std::to_string(h->out.base->n_faces()) + " / " +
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
    return render::box_union(bounding_box(*h.out.base), bounding_box(h.other));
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
        if (uploaded_base_ != h.out.base.get()) {
            gpu_base_ = std::make_unique<GpuMesh>(*h.out.base, h.out.base->colors);
            gpu_diff_ = std::make_unique<GpuMesh>(*h.out.base);
            uploaded_base_ = h.out.base.get();
            // 20k triangles per view: llvmpipe draws about 0.34 µs per triangle plus a fixed
            // cost per view, so a frame of three views fits 50 ms (30k measured 51 ms).
            proxy_base_ = make_proxy(*h.out.base, proxy_faces);
            gpu_proxy_base_.reset();
            gpu_proxy_diff_.reset();
            if (!proxy_base_.mesh.faces.empty()) {
                gpu_proxy_base_ = std::make_unique<GpuMesh>(
                    proxy_base_.mesh, h.out.base->colors.empty()
                                          ? std::vector<Rgba>{}
                                          : gather(h.out.base->colors, proxy_base_));
                gpu_proxy_diff_ = std::make_unique<GpuMesh>(proxy_base_.mesh);
            }
        }
        if (uploaded_other_ != &h.other) {
            gpu_other_ = std::make_unique<GpuMesh>(h.other, h.other.colors);
            proxy_other_ = make_proxy(h.other, proxy_faces);
            gpu_proxy_other_.reset();
            if (!proxy_other_.mesh.faces.empty()) {
                gpu_proxy_other_ = std::make_unique<GpuMesh>(
                    proxy_other_.mesh, h.other.colors.empty()
                                           ? std::vector<Rgba>{}
                                           : gather(h.other.colors, proxy_other_));
            }
            uploaded_other_ = &h.other;
        }
        const ScalarField* f = current_field();
        gpu_extra_.reset();
        mapped_ = MappingOutput{};
        if (!f) {
            gpu_diff_->set_colors(std::vector<Rgba>(h.out.base->n_vertices(), neutral));
            if (gpu_proxy_diff_) {
                gpu_proxy_diff_->set_colors(
                    std::vector<Rgba>(proxy_base_.mesh.n_vertices(), neutral));
            }
            return;
        }
        if (f->kind == FieldKind::Flags && layout_ != Layout::Overlay) {
            // Categories, not a scale: one colour per flag and a counted legend, as the figures.
            mapped_ = engine::flag_colors(*f);
            map_ms_ =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count();
            gpu_diff_->set_offset({0, 0, 0});
            if (gpu_proxy_diff_) {
                gpu_proxy_diff_->set_offset({0, 0, 0});
            }
            histogram_ = {};
            recolour_ = true;
            return;
        }
        const ComponentInfo& info = active_mapping();
        MappingInput in{*h.out.base, *f};
        in.other = &h.other;
        // As compare --images: clip:99 unless the range was set (the slider, the Range field) or
        // the full data range asked for, so that one sliver no longer paints BASE blue.
        ParamOverrides overrides = editors_.at(info.id).overrides();
        if (!full_range_) {
            engine::use_figure_range(
                info,
                engine::pooled_range({&f->values}, engine::RangeRule{}, default_overflow_threshold),
                overrides);
        }
        mapped_ = engine::apply_mapping(reg_, info, overrides, in);
        map_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count();
        if (!mapped_.geometry.faces.empty()) {
            gpu_extra_ = std::make_unique<GpuMesh>(mapped_.geometry, mapped_.geometry.colors);
        }
        gpu_diff_->set_offset(mapped_.mesh_offset);
        if (gpu_proxy_diff_) {
            gpu_proxy_diff_->set_offset(mapped_.mesh_offset);
        }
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
            gpu_diff_->set_colors(std::vector<Rgba>(h.out.base->n_vertices(), neutral));
        }
        if (gpu_proxy_diff_) {
            gpu_proxy_diff_->set_colors(std::vector<Rgba>(proxy_base_.mesh.n_vertices(), neutral));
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
    if (gpu_proxy_diff_) {
        gpu_proxy_diff_->set_colors(gather(c, proxy_base_));
    }
    glFinish();
    recolour_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace meshdiff::gui

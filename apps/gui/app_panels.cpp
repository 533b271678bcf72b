// SPDX-License-Identifier: MIT
// The panel: parameter editors, numbers, colour bar and histogram, inspector, exports.
#include "app_state.h"

namespace meshdiff::gui {

namespace {

//! A tooltip wrapped at about 35 characters' width, so long help never runs off the window.
void wrapped_tooltip(const std::string& text)
{
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 35.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace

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
                wrapped_tooltip(w.tooltip);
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
    if (!ImGui::BeginTable("numbers", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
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
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", r.percent_of_diagonal.c_str());
    }
    ImGui::EndTable();
}

void App::draw_color_bar()
{
    const ScalarField* f = current_field();
    if (!f) {
        return;
    }
    if (mapped_.ramp.empty()) {
        // A flag field (or a mapping without a scale): its legend only.
        ImGui::TextWrapped("%s", f->name.c_str());
        for (const auto& e : mapped_.legend) {
            ImGui::ColorButton(e.label.c_str(), ImVec4(e.color.r, e.color.g, e.color.b, 1),
                               ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
            ImGui::SameLine();
            ImGui::TextWrapped("%s", e.label.c_str());
        }
        return;
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float w = ImGui::GetContentRegionAvail().x;
    // The field and its unit on their own line, clear of the numbers below the bar.
    ImGui::TextWrapped("%s%s", f->name.c_str(),
                       f->unit.empty() ? "" : (" [" + f->unit + "]").c_str());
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
    // Ticks at round values (the figures' rule), each label centred under its tick and kept
    // inside the bar's width; a label that would overlap its left neighbour is skipped.
    const double lo = mapped_.range.lo, hi_v = mapped_.range.hi;
    const float text_h = ImGui::GetTextLineHeight();
    float last_right = -1e9f;
    for (const render::Tick& t : render::nice_ticks(lo, hi_v, std::max(2, int(w / 70)))) {
        const float x = hi_v > lo ? p.x + w * float((t.value - lo) / (hi_v - lo)) : p.x;
        dl->AddLine(ImVec2(x, p.y + bar_h), ImVec2(x, p.y + bar_h + 4), IM_COL32(30, 30, 30, 255));
        const float tw = ImGui::CalcTextSize(t.label.c_str()).x;
        const float left = std::clamp(x - 0.5f * tw, p.x, p.x + w - tw);
        if (left > last_right + 6) {
            dl->AddText(ImVec2(left, p.y + bar_h + 5), ImGui::GetColorU32(ImGuiCol_Text),
                        t.label.c_str());
            last_right = left + tw;
        }
    }
    ImGui::Dummy(ImVec2(w, bar_h + 6 + text_h));
    // The range as a two-handle slider (Polyscope's habit): dragging sets the mapping's range
    // to fixed:LO,HI over the field's data span; "Data range" goes back to the default.
    draw_range_slider(*f);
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

void App::draw_range_slider(const ScalarField& f)
{
    const ComponentInfo& info = active_mapping();
    ParamEditor& ed = editors_.at(info.id);
    if (!engine::takes_range(info)) {
        return;
    }
    double data_lo = INFINITY, data_hi = -INFINITY;
    for (const double v : f.values) {
        if (std::isfinite(v) && std::abs(v) <= 3.4e10) {
            data_lo = std::min(data_lo, v);
            data_hi = std::max(data_hi, v);
        }
    }
    if (!(data_hi > data_lo)) {
        return;
    }
    float range[2] = {float(mapped_.range.lo), float(mapped_.range.hi)};
    const float speed = float((data_hi - data_lo) / 300);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
    if (ImGui::DragFloatRange2("##range", &range[0], &range[1], speed, float(data_lo),
                               float(data_hi), "%.4g", "%.4g", ImGuiSliderFlags_AlwaysClamp) &&
        range[1] > range[0]) {
        char text[96];
        std::snprintf(text, sizeof text, "fixed:%.9g,%.9g", range[0], range[1]);
        try {
            ed.set_text("range", text);
            full_range_ = false;
            remap_ = true;
        } catch (const std::exception& e) {
            set_error(e.what());
        }
    }
    if (ImGui::IsItemHovered()) {
        wrapped_tooltip(
            "drag either end to set the colour range (the mapping's range becomes "
            "fixed:LO,HI); values beyond are drawn in the end colours");
    }
    ImGui::SameLine();
    if (ImGui::SmallButton(full_range_ ? "99th pct" : "Data range")) {
        // Toggles between the default clip:99 and the paper's full data range.
        full_range_ = !full_range_;
        ed.set_text("range", "data");
        remap_ = true;
    }
    if (ImGui::IsItemHovered()) {
        wrapped_tooltip(full_range_ ? "back to the default: up to the 99th percentile"
                                    : "the paper's dynamic scaling: the whole data range");
    }
}

void App::write_export(const std::string& what, const std::string& path)
{
    if (results_.empty()) {
        throw InvalidInputError("nothing to export yet: compute a comparison first");
    }
    const auto& r = results_[current_].holder->out;
    // The same calls as `meshdiff compare --report/--csv/--fields`, byte for byte.
    if (what == "report") {
        write_file_atomic(path, engine::to_json(r.report).dump(2) + "\n");
    } else if (what == "csv") {
        write_file_atomic(path, [&](ByteSink& sink) {
            engine::write_fields_csv(sink, *r.base, r.vertex_fields);
        });
    } else {
        TriangleMesh m = *r.base;
        for (const auto& f : r.vertex_fields) {
            m.set_vertex_field(f.name, f.values);
        }
        for (const auto& f : r.face_fields) {
            m.set_face_field(f.name, f.values);
        }
        save_mesh(reg_, m, path, all_overrides());
    }
}

void App::export_file(const std::string& what, const std::string& path)
{
    try {
        write_export(what, path);
        set_status("wrote " + path);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
}

void App::export_all(const std::string& report, const std::string& csv, const std::string& ply,
                     const std::string& views, const std::string& session)
{
    try {
        std::vector<std::string> written;
        OutputBatch batch;
        for (const auto& [what, path] :
             {std::pair{"report", &report}, std::pair{"csv", &csv}, std::pair{"ply", &ply}}) {
            if (!path->empty()) {
                write_export(what, *path);
                written.push_back(*path);
            }
        }
        if (!views.empty()) {
            write_views(views);
            written.push_back("the view PNGs in " + views);
        }
        if (!session.empty()) {
            save_session(session, current_session());
            written.push_back(session);
        }
        batch.commit();
        std::string line = "wrote";
        for (std::size_t i = 0; i < written.size(); ++i) {
            line += (i ? ", " : " ") + written[i];
        }
        set_status(line);
    } catch (const std::exception& e) {
        set_error(e.what());
    }
}

void App::draw_log()
{
    if (!log_ || !ImGui::CollapsingHeader("Log")) {
        return;
    }
    const std::vector<std::string> lines = log_->recent();
    ImGui::BeginChild("##log", ImVec2(0, 160), true, ImGuiWindowFlags_HorizontalScrollbar);
    for (const auto& line : lines) {
        const bool error = line.rfind("error:", 0) == 0;
        const bool warning = line.rfind("warning:", 0) == 0;
        if (error || warning) {
            ImGui::PushStyleColor(ImGuiCol_Text,
                                  error ? ImVec4(0.8f, 0.1f, 0.1f, 1) : ImVec4(0.65f, 0.4f, 0, 1));
        }
        ImGui::TextUnformatted(line.c_str());
        if (error || warning) {
            ImGui::PopStyleColor();
        }
    }
    // Follow the newest line unless the user scrolled up.
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) {
        ImGui::SetScrollHereY(1.0f);
    }
    ImGui::EndChild();
}

void App::draw_inspect()
{
    if (!pick_ || results_.empty()) {
        return;
    }
    const auto& h = *results_[current_].holder;
    const PickInfo& p = *pick_;
    ImGui::SetNextWindowPos(ImVec2(panel_w_ + 8, ImGui::GetIO().DisplaySize.y - 8), 0,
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
    // Resizable by its right edge (labels and help no longer cut off); the views take the rest.
    ImGui::SetNextWindowSize(ImVec2(panel_w_, io.DisplaySize.y));
    ImGui::SetNextWindowSizeConstraints(
        ImVec2(320, io.DisplaySize.y),
        ImVec2(std::max(320.0f, io.DisplaySize.x * 0.6f), io.DisplaySize.y));
    ImGui::Begin("meshdiff", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
    if (ImGui::GetWindowWidth() != panel_w_) {
        panel_w_ = ImGui::GetWindowWidth();
        drawn_key_.clear();  // the views' size changed: lay out and draw them again
    }
    const bool busy = worker_.busy();
    ImGui::PushItemWidth(panel_w_ * 0.52f);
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
                    wrapped_tooltip(f.label);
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
                    wrapped_tooltip(c->description);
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
    draw_log();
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
        if (ImGui::Button("Export all")) {
            export_all(report_path_, csv_path_, ply_path_, shot_dir_, "");
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(
                "the report, CSV, fields PLY and view PNGs above, together: all "
                "are written, or none is");
        }
    }
    ImGui::Separator();
    ImGui::TextDisabled("drag: orbit  right/shift-drag: pan  wheel: zoom  click: inspect");
    ImGui::TextDisabled("keys: R reset  F fit  1/2/3 layout  Space play/pause");
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace meshdiff::gui

// SPDX-License-Identifier: MIT
// The three synchronised views: layout, drawing, picking and camera input.
#include "app_state.h"

namespace meshdiff::gui {

void App::layout_views(float w, float h)
{
    const float x0 = panel_w_, y0 = 0;
    const float title = ImGui::GetFrameHeight();
    std::vector<std::pair<ViewKind, ImVec4>> want;
    const float vw = w - x0, vh = h - y0;
    if (layout_ == Layout::SideBySide) {
        // The paper's order (Figures 7-10), as the figures: OTHER | BASE | difference on BASE.
        const float cw = std::floor(vw / 3);
        want = {{ViewKind::Other, {x0, y0, cw, vh}},
                {ViewKind::Base, {x0 + cw, y0, cw, vh}},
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
    // Software GL (llvmpipe) takes seconds for a 1M-triangle view: draw only what changed, and
    // while the camera moves (it changed in the last 0.2 s) draw the proxies; full resolution
    // follows once it rests.
    std::ostringstream camera;
    camera.precision(17);
    camera << orbit_.azimuth << ' ' << orbit_.elevation << ' ' << orbit_.zoom << ' ' << orbit_.pan.x
           << ' ' << orbit_.pan.y << ' ' << orbit_.pan.z;
    const auto now = std::chrono::steady_clock::now();
    if (camera.str() != drawn_camera_) {
        last_motion_ = now;
    }
    const bool moving = now - last_motion_ < std::chrono::milliseconds(200);
    const bool proxies = moving && (gpu_proxy_base_ || gpu_proxy_other_);
    std::ostringstream key;
    key << camera.str() << ' ' << int(shading_) << ' ' << int(layout_) << ' ' << scene_version_
        << ' ' << proxies;
    for (const auto& v : views_) {
        key << ' ' << int(v.kind) << ' ' << v.w << ' ' << v.h;
    }
    if (key.str() == drawn_key_) {
        return;
    }
    drawn_key_ = key.str();
    drawn_camera_ = camera.str();
    proxy_drawn_ = proxies;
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
                    meshes = {proxies && gpu_proxy_base_ ? gpu_proxy_base_.get() : gpu_base_.get()};
                    break;
                case ViewKind::Other:
                    meshes = {proxies && gpu_proxy_other_ ? gpu_proxy_other_.get()
                                                          : gpu_other_.get()};
                    break;
                case ViewKind::Difference:
                    meshes = {proxies && gpu_proxy_diff_ ? gpu_proxy_diff_.get() : gpu_diff_.get()};
                    // Glyphs and overlays are extra geometry: left out while moving.
                    if (gpu_extra_ && !proxies) {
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
    const TriangleMesh& mesh = on_base ? *h.out.base : h.other;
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
        bvh = std::make_unique<TriangleBvh>(on_base ? h.other : *h.out.base);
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

}  // namespace meshdiff::gui

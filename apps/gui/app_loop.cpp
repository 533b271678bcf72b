// SPDX-License-Identifier: MIT
// One frame of the window, dropped files, saved views, and the window itself.
#include "app_state.h"

namespace meshdiff::gui {

void App::write_views(const std::string& dir)
{
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);  // as `compare --images` does
    if (ec) {
        throw IOError(dir + ": cannot make the folder: " + ec.message());
    }
    const char* stems[] = {"view_base", "view_other", "view_difference"};
    for (const auto& v : views_) {
        const auto path = std::filesystem::path(dir) / (std::string(stems[int(v.kind)]) + ".png");
        v.target->read().write_png(path);
    }
}

void App::save_views(const std::string& dir)
{
    try {
        write_views(dir);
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
    // --orbit N: one step of the turn per frame once the first result is shown.
    const bool orbit_ready = !results_.empty() && !worker_.busy() && !remap_;
    if (options_.orbit > 0 && orbit_ready && orbit_done_ < options_.orbit) {
        orbit_.azimuth += 360.0 / options_.orbit;
        ++orbit_done_;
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
    if (options_.orbit > 0 && !orbit_reported_ && drew_views_) {
        if (proxy_drawn_ || orbit_done_ < options_.orbit) {
            orbit_ms_.push_back(render_ms_);
        } else if (orbit_done_ == options_.orbit) {
            // The turn is over and the camera rested: this frame drew full resolution.
            double sum = 0, top = 0;
            for (const double ms : orbit_ms_) {
                sum += ms;
                top = std::max(top, ms);
            }
            std::ostringstream line;
            line.precision(4);
            line << "orbit " << options_.orbit
                 << " steps: " << (orbit_ms_.empty() ? 0 : sum / double(orbit_ms_.size()))
                 << " ms mean, " << top << " ms max per frame while moving (proxies of "
                 << proxy_base_.mesh.n_faces() << " and " << proxy_other_.mesh.n_faces()
                 << " triangles; 0: the mesh itself); full resolution at rest " << render_ms_
                 << " ms";
            set_status(line.str());
            orbit_reported_ = true;
        }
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
        if (!options_.report.empty() || !options_.csv.empty() || !options_.fields.empty() ||
            !options_.save_views.empty() || !options_.save_session.empty()) {
            export_all(options_.report, options_.csv, options_.fields, options_.save_views,
                       options_.save_session);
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
        const bool orbit_pending = options_.orbit > 0 && !orbit_reported_ && waited <= 300;
        if ((idle_frames_ >= options_.frames && !orbit_pending) || waited > 300) {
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
        // The Log panel's lines, and errors on stderr as "meshdiff-gui: error: ...".
        std::optional<app::AppLog> log;
        try {
            app::AppLogOptions lo;
            lo.level = options.log_level;
            lo.verbose = options.verbose;
            lo.file = options.log_file;
            lo.keep_lines = 500;
            lo.name = "meshdiff-gui";
            log.emplace(lo, std::cerr);
        } catch (const std::exception& e) {
            std::cerr << "meshdiff-gui: error: " << e.what() << "\n";
            rc = 1;
        }
        std::unique_ptr<App> app;
        try {
            if (log) {
                app = std::make_unique<App>(options, window, &*log);
            }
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
            if (app->failed()) {
                rc = 1;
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

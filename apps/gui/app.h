// SPDX-License-Identifier: MIT
// The ImGui/GLFW host. Everything it computes goes through the engine (compare_meshes,
// run_simplify, apply_mapping, fields_csv), so its numbers and exports are the CLI's.
#pragma once

#include <string>
#include <vector>

#include "meshdiff/registry.h"

namespace meshdiff::gui {

struct AppOptions
{
    std::string base, other;           //!< paths or gen: URIs; empty: typed in the UI
    std::vector<std::string> metrics;  //!< ids or short names; empty: distance
    std::vector<std::string> plugin_dirs;
    ParamOverrides overrides;  //!< `--set`
    std::string session;       //!< a session JSON to open first
    std::string mapping, field, layout, shading;
    //! "ID:RATIO": simplify BASE with that simplifier at start (OTHER is its output).
    std::string simplify;
    //! Window pixel to click once the first result is shown (scripted inspection); x < 0: none.
    double inspect_x = -1, inspect_y = -1;
    //! Written once the first result is in, exactly as `meshdiff compare --report/--csv/--fields`.
    std::string report, csv, fields;
    std::string save_session;  //!< the session JSON, written with the exports
    std::string save_views;    //!< a folder: view_base.png, view_other.png, view_difference.png
    double time = -1;          //!< ranked-animation time in [0, 1] to show first; < 0: all revealed
    double cancel_after = -1;  //!< press Cancel this many seconds into the first job (scripts)
    std::string screenshot;    //!< write the window as PNG after `frames` idle frames, then exit
    int frames = 0;            //!< 0: run until the window is closed
    int width = 1400, height = 860;
    //! Script: turn the camera through 360° in N steps once the first result is shown, and
    //! print the mean and largest drawing time per step and the full drawing at rest.
    int orbit = 0;
    //! The log (apps/log): --log-level, -v, --log-file; MESHDIFF_LOG is read too.
    std::string log_level, log_file;
    bool verbose = false;
};

//! Runs the window until it is closed (or the screenshot is written). Errors of files and
//! plugins are shown in the window; only a missing display or OpenGL makes it return 1.
int run_app(const AppOptions& options);

}  // namespace meshdiff::gui

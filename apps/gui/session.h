// SPDX-License-Identifier: MIT
// A GUI session as JSON: the two meshes, the metrics and every changed parameter (in the CLI's
// `--set ID.key=value` form), the mapping and the camera, so a saved view can be reopened.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "meshdiff/registry.h"
#include "view_camera.h"

namespace meshdiff::gui {

//! The three views' arrangement: side by side, one overlay view (mapping.overlay), one large view.
enum class Layout { SideBySide, Overlay, Single };

struct Session
{
    std::string base, other;  //!< paths or gen: URIs
    std::vector<std::string> metrics;
    ParamOverrides overrides;  //!< "ID.key" -> text, every component
    std::string field;         //!< the field shown on BASE
    std::string mapping;       //!< mapping id; empty: the CLI's choice for the field
    std::string simplifier;    //!< the simplifier id picked for "Simplify"
    double simplify_ratio = 0.1;
    Orbit camera;
    Layout layout = Layout::SideBySide;
    std::string shading = "smooth";  //!< render::parse_shading names
    std::uint64_t seed = 0;
    bool both_directions = false;
};

std::string_view to_string(Layout layout);
//! \throw ParamError "layout 'x': expected side-by-side, overlay or single".
Layout parse_layout(std::string_view text);

//! {"format": "meshdiff-gui-session", "version": 1, ...}.
nlohmann::ordered_json session_to_json(const Session& session);
//! \throw ParamError naming `source` and the key that is missing or has the wrong type.
Session session_from_json(const nlohmann::json& j, std::string_view source);

//! Writes the JSON atomically. \throw IOError.
void save_session(const std::filesystem::path& path, const Session& session);
//! \throw IOError (unreadable, not JSON), ParamError (not a session).
Session load_session(const std::filesystem::path& path);

}  // namespace meshdiff::gui

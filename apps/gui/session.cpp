// SPDX-License-Identifier: MIT
#include "session.h"

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"

namespace meshdiff::gui {

namespace {
constexpr const char* format_name = "meshdiff-gui-session";
}  // namespace

std::string_view to_string(Layout layout)
{
    switch (layout) {
        case Layout::SideBySide:
            return "side-by-side";
        case Layout::Overlay:
            return "overlay";
        case Layout::Single:
            return "single";
    }
    return "side-by-side";
}

Layout parse_layout(std::string_view text)
{
    for (Layout l : {Layout::SideBySide, Layout::Overlay, Layout::Single}) {
        if (to_string(l) == text) {
            return l;
        }
    }
    throw ParamError("layout '" + std::string(text) +
                     "': expected side-by-side, overlay or single");
}

nlohmann::ordered_json session_to_json(const Session& s)
{
    nlohmann::ordered_json j;
    j["format"] = format_name;
    j["version"] = 1;
    j["base"] = s.base;
    j["other"] = s.other;
    j["metrics"] = s.metrics;
    j["params"] = nlohmann::ordered_json::object();
    for (const auto& [k, v] : s.overrides) {
        j["params"][k] = v;
    }
    j["field"] = s.field;
    j["mapping"] = s.mapping;
    j["simplifier"] = s.simplifier;
    j["simplify_ratio"] = s.simplify_ratio;
    j["camera"] = {{"azimuth", s.camera.azimuth},
                   {"elevation", s.camera.elevation},
                   {"zoom", s.camera.zoom},
                   {"pan", {s.camera.pan.x, s.camera.pan.y, s.camera.pan.z}}};
    j["layout"] = to_string(s.layout);
    j["shading"] = s.shading;
    j["seed"] = s.seed;
    j["both_directions"] = s.both_directions;
    return j;
}

Session session_from_json(const nlohmann::json& j, std::string_view source)
{
    const std::string src(source);
    if (!j.is_object() || j.value("format", "") != format_name) {
        throw ParamError(src + ": not a meshdiff-gui session (\"format\" is not \"" + format_name +
                         "\")");
    }
    try {
        Session s;
        s.base = j.at("base").get<std::string>();
        s.other = j.at("other").get<std::string>();
        s.metrics = j.at("metrics").get<std::vector<std::string>>();
        for (const auto& [k, v] : j.at("params").items()) {
            s.overrides[k] = v.get<std::string>();
        }
        s.field = j.at("field").get<std::string>();
        s.mapping = j.at("mapping").get<std::string>();
        s.simplifier = j.value("simplifier", "");
        s.simplify_ratio = j.value("simplify_ratio", 0.1);
        const auto& c = j.at("camera");
        s.camera.azimuth = c.at("azimuth").get<double>();
        s.camera.elevation = c.at("elevation").get<double>();
        s.camera.zoom = c.at("zoom").get<double>();
        const auto pan = c.at("pan").get<std::vector<double>>();
        if (pan.size() != 3) {
            throw ParamError(src + ": camera.pan must have 3 numbers");
        }
        s.camera.pan = {pan[0], pan[1], pan[2]};
        if (!(s.camera.zoom > 0)) {
            throw ParamError(src + ": camera.zoom must be > 0");
        }
        s.layout = parse_layout(j.at("layout").get<std::string>());
        s.shading = j.at("shading").get<std::string>();
        s.seed = j.value("seed", std::uint64_t{0});
        s.both_directions = j.value("both_directions", false);
        return s;
    } catch (const nlohmann::json::exception& e) {
        throw ParamError(src + ": bad session: " + e.what());
    }
}

void save_session(const std::filesystem::path& path, const Session& session)
{
    write_file_atomic(path, session_to_json(session).dump(2) + "\n");
}

Session load_session(const std::filesystem::path& path)
{
    const std::string text = read_file(path);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw IOError(path.string() + ": not JSON: " + e.what());
    }
    return session_from_json(j, path.string());
}

}  // namespace meshdiff::gui

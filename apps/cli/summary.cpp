// SPDX-License-Identifier: MIT
#include "summary.h"

#include <cstdio>

namespace meshdiff::cli {

nlohmann::ordered_json mesh_summary(const TriangleMesh& mesh, const std::string& path)
{
    const Aabb box = bounding_box(mesh);
    nlohmann::ordered_json j;
    j["path"] = path;
    j["vertices"] = mesh.n_vertices();
    j["faces"] = mesh.n_faces();
    j["source_polygons"] = mesh.source_polygons ? mesh.source_polygons : mesh.n_faces();
    j["bbox_min"] = {box.min.x, box.min.y, box.min.z};
    j["bbox_max"] = {box.max.x, box.max.y, box.max.z};
    j["bbox_diagonal"] = box.diagonal();
    auto names = nlohmann::ordered_json::array();
    for (const auto& f : mesh.vertex_fields) {
        names.push_back(f.name);
    }
    j["vertex_fields"] = names;
    j["has_normals"] = !mesh.normals.empty();
    j["has_colors"] = !mesh.colors.empty();
    return j;
}

std::string format_summary(const nlohmann::ordered_json& s)
{
    std::string out;
    char buf[256];
    auto vec = [&](const nlohmann::ordered_json& v) {
        std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v[0].get<double>(), v[1].get<double>(),
                      v[2].get<double>());
        return std::string(buf);
    };
    for (const auto& [key, value] : s.items()) {
        std::string text;
        if (key == "bbox_min" || key == "bbox_max") {
            text = vec(value);
        } else if (value.is_number_float()) {
            std::snprintf(buf, sizeof buf, "%.9g", value.get<double>());
            text = buf;
        } else if (value.is_string()) {
            text = value.get<std::string>();
        } else if (value.is_array()) {
            for (const auto& e : value) {
                text += (text.empty() ? "" : ", ") + (e.is_string() ? e.get<std::string>() : e.dump());
            }
            text = text.empty() ? "none" : text;
        } else {
            text = value.dump();
        }
        out += key + ": " + text + "\n";
    }
    return out;
}

} // namespace meshdiff::cli

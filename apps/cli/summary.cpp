// SPDX-License-Identifier: MIT
#include "summary.h"

#include <cmath>
#include <cstdio>

#include "meshdiff/comparison.h"

namespace meshdiff::cli {

using json = nlohmann::ordered_json;

json number(double v)
{
    return std::isfinite(v) ? json(v) : json(nullptr);
}

void set_path(json& j, const std::string& path, const json& v)
{
    json* at = &j;
    std::size_t start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
        if (dot == std::string::npos) {
            (*at)[key] = v;
            return;
        }
        at = &(*at)[key];
        start = dot + 1;
    }
}

namespace {

// Runs a metric plugin on the mesh against itself and returns its "base.*" numbers.
// The scalars of metric `id` for one mesh: from `known` when the run already has them, else by
// running the metric on the mesh against itself.
std::vector<std::pair<std::string, double>> self_scalars(Registry& reg, const char* id,
                                                         const TriangleMesh& mesh,
                                                         const KnownScalars* known,
                                                         const std::string& side)
{
    const ComponentInfo* info = reg.try_find(ComponentKind::Metric, id);
    if (!info) {
        return {};
    }
    std::vector<std::pair<std::string, double>> computed;
    const std::vector<std::pair<std::string, double>>* scalars = nullptr;
    std::string prefix = side + ".", suffix = "." + side;
    if (known && known->count(info->id) > 0) {
        scalars = &known->at(info->id);
    } else {
        const Comparison cmp(mesh, mesh);
        const ParamSet params(info->params);
        computed = Registry::invoke(*info, [&] {
                       return reg.metric(*info).compute(cmp, params, Progress::none());
                   }).scalars;
        scalars = &computed;
        prefix = "base.";
        suffix = ".base";
    }
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [k, v] : *scalars) {
        if (k.rfind(prefix, 0) == 0) {
            out.emplace_back(k.substr(prefix.size()), v);
        } else if (k.size() > suffix.size() &&
                   k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0) {
            out.emplace_back(k.substr(0, k.size() - suffix.size()), v);
        }
    }
    return out;
}

}  // namespace

json mesh_summary(Registry& reg, const TriangleMesh& mesh, const std::string& path, bool full,
                  const KnownScalars* known, const std::string& side)
{
    const Aabb box = bounding_box(mesh);
    json j;
    j["path"] = path;
    j["vertices"] = mesh.n_vertices();
    j["faces"] = mesh.n_faces();
    for (const auto& [k, v] : full ? self_scalars(reg, "metric.topology", mesh, known, side)
                                   : std::vector<std::pair<std::string, double>>{}) {
        if (k == "edges" || k == "components" || k == "boundary_loops" ||
            k == "euler_characteristic" || k == "genus" || k == "non_manifold_edges" ||
            k == "non_manifold_vertices" || k == "degenerate_faces" ||
            k == "unreferenced_vertices" || k == "boundary_edges" || k == "closed_components" ||
            k == "inconsistent_edges") {
            j[k] = static_cast<long long>(v);
        }
    }
    for (const auto& [k, v] : full ? self_scalars(reg, "metric.area_volume", mesh, known, side)
                                   : std::vector<std::pair<std::string, double>>{}) {
        j[k] = number(v);
    }
    j["bbox_min"] = {box.min.x, box.min.y, box.min.z};
    j["bbox_max"] = {box.max.x, box.max.y, box.max.z};
    j["bbox_diagonal"] = box.diagonal();
    j["source_polygons"] = mesh.source_polygons ? mesh.source_polygons : mesh.n_faces();
    auto names = json::array();
    for (const auto& f : mesh.vertex_fields) {
        names.push_back(f.name);
    }
    j["vertex_fields"] = names;
    j["has_normals"] = !mesh.normals.empty();
    j["has_colors"] = !mesh.colors.empty();
    return j;
}

std::string format_summary(const json& s)
{
    std::string out;
    char buf[256];
    auto vec = [&](const json& v) {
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
                text +=
                    (text.empty() ? "" : ", ") + (e.is_string() ? e.get<std::string>() : e.dump());
            }
            text = text.empty() ? "none" : text;
        } else {
            text = value.dump();
        }
        out += key + ": " + text + "\n";
    }
    return out;
}

}  // namespace meshdiff::cli

// SPDX-License-Identifier: MIT
// The study spec (SPEC.json): parsing and validation against the registry.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/figure_range.h"
#include "meshdiff/engine/study.h"

namespace meshdiff::engine {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// ---- spec parsing -------------------------------------------------------------------------

//! Errors name the spec file and the JSON path of the bad entry.
struct SpecReader
{
    std::string file;

    [[noreturn]] void fail(const std::string& path, const std::string& what) const
    {
        throw InvalidInputError(file + ": " + path + ": " + what);
    }

    void only_keys(const json& j, const std::string& path,
                   std::initializer_list<const char*> allowed) const
    {
        for (const auto& [k, v] : j.items()) {
            if (std::find_if(allowed.begin(), allowed.end(),
                             [&](const char* a) { return k == a; }) == allowed.end()) {
                std::string list;
                for (const char* a : allowed) {
                    list += (list.empty() ? "" : ", ") + std::string(a);
                }
                fail(path + "." + k, "unknown key (known: " + list + ")");
            }
        }
    }

    std::string string_at(const json& j, const std::string& path) const
    {
        if (!j.is_string() || j.get<std::string>().empty()) {
            fail(path, "expected a non-empty string, got " + j.dump());
        }
        return j.get<std::string>();
    }

    double number_at(const json& j, const std::string& path) const
    {
        if (!j.is_number() || !std::isfinite(j.get<double>())) {
            fail(path, "expected a finite number, got " + j.dump());
        }
        return j.get<double>();
    }

    const json& array_at(const json& root, const char* key, bool required) const
    {
        static const json empty = json::array();
        if (!root.contains(key)) {
            if (required) {
                fail(std::string("$.") + key, "missing (an array is required)");
            }
            return empty;
        }
        const json& a = root[key];
        if (!a.is_array() || (required && a.empty())) {
            fail(std::string("$.") + key, "expected a non-empty array");
        }
        return a;
    }

    //! A parameter value as the text form the registry parses.
    std::string param_text(const json& v, const std::string& path) const
    {
        if (v.is_string())
            return v.get<std::string>();
        if (v.is_boolean())
            return v.get<bool>() ? "true" : "false";
        if (v.is_number_integer() || v.is_number_unsigned())
            return v.dump();
        if (v.is_number_float()) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
            return buf;
        }
        fail(path, "expected a string, number or boolean, got " + v.dump());
    }

    //! {"key": value, ...} for component `info`, checked against its specs.
    ParamOverrides params_at(const json& j, const std::string& path,
                             const ComponentInfo& info) const
    {
        ParamOverrides out;
        if (!j.is_object()) {
            fail(path, "expected an object of parameters");
        }
        for (const auto& [k, v] : j.items()) {
            const std::string text = param_text(v, path + "." + k);
            try {
                Registry::params_for(info, {{info.id + "." + k, text}});
            } catch (const std::exception& e) {
                fail(path + "." + k, e.what());
            }
            out[info.id + "." + k] = text;
        }
        return out;
    }
};

std::string line_col(const std::string& text, std::size_t byte)
{
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return std::to_string(line) + ":" + std::to_string(col);
}

std::string level_label(const TargetSpec& t)
{
    char buf[64];
    switch (t.kind) {
        case SimplifyTarget::Kind::FaceCount:
            std::snprintf(buf, sizeof buf, "%.0f faces", t.value);
            break;
        case SimplifyTarget::Kind::Ratio:
            std::snprintf(buf, sizeof buf, "ratio %g", t.value);
            break;
        case SimplifyTarget::Kind::MaxError:
            std::snprintf(buf, sizeof buf, t.percent_of_diagonal ? "error %g%%diag" : "error %g",
                          t.value);
            break;
    }
    return buf;
}

}  // namespace

StudySpec parse_study_spec(const std::string& text, const fs::path& spec_path,
                           const Registry& registry)
{
    const SpecReader r{spec_path.string()};
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        const std::string what = e.what();
        const auto colon = what.find("error:");  // "[json.exception.parse_error.101] parse error at
                                                 // line 1, column 2: syntax error ..."
        throw InvalidInputError(spec_path.string() + ":" + line_col(text, e.byte) + ": " +
                                (colon == std::string::npos ? what : what.substr(colon + 7)));
    }
    if (!root.is_object()) {
        r.fail("$", "a study spec is a JSON object");
    }
    r.only_keys(root, "$",
                {"name", "description", "seed", "base", "data_dir", "datasets", "methods", "levels",
                 "metrics", "precomputed", "images", "overflow_threshold", "stats_exclude"});
    StudySpec spec;
    spec.name =
        root.contains("name") ? r.string_at(root["name"], "$.name") : spec_path.stem().string();
    if (root.contains("description")) {
        spec.description = r.string_at(root["description"], "$.description");
    }
    if (root.contains("seed")) {
        if (!root["seed"].is_number_unsigned() && !root["seed"].is_number_integer()) {
            r.fail("$.seed", "expected a non-negative integer");
        }
        if (root["seed"].get<std::int64_t>() < 0) {
            r.fail("$.seed", "expected a non-negative integer");
        }
        spec.seed = root["seed"].get<std::uint64_t>();
    }
    if (root.contains("stats_exclude")) {
        const json& x = root["stats_exclude"];
        std::vector<std::string> names;
        if (!x.is_array()) {
            r.fail("$.stats_exclude", "expected an array of \"boundary\", \"non_manifold\"");
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
            names.push_back(r.string_at(x[i], "$.stats_exclude[" + std::to_string(i) + "]"));
        }
        try {
            spec.stats_exclude = stats_exclude_bits(names);
        } catch (const InvalidInputError& e) {
            r.fail("$.stats_exclude", e.what());
        }
    }
    if (root.contains("overflow_threshold")) {
        const json& t = root["overflow_threshold"];
        if (!t.is_number() || !(t.get<double>() > 0) || !std::isfinite(t.get<double>())) {
            r.fail("$.overflow_threshold", "expected a finite number > 0");
        }
        spec.overflow_threshold = t.get<double>();
    }
    if (root.contains("base")) {
        spec.base = r.string_at(root["base"], "$.base");
        if (spec.base != "reference" && spec.base != "simplified") {
            r.fail("$.base", "expected \"reference\" or \"simplified\"");
        }
    }

    const fs::path spec_dir = spec_path.parent_path();
    fs::path data_dir;
    if (root.contains("data_dir")) {
        data_dir = r.string_at(root["data_dir"], "$.data_dir");
        if (data_dir.is_relative())
            data_dir = spec_dir / data_dir;
    } else if (const char* env = std::getenv("MESHDIFF_DATA"); env && *env) {
        data_dir = env;
    } else {
        data_dir = spec_dir / ".." / ".." / "shared" / "data";
    }
    auto resolve = [&](const std::string& source, const std::string& path) -> std::string {
        if (is_uri(source))
            return source;
        const fs::path p(source);
        if (p.is_absolute())
            return source;
        for (const fs::path& candidate : {spec_dir / p, data_dir / p}) {
            if (fs::exists(candidate))
                return candidate.lexically_normal().string();
        }
        r.fail(path, "mesh '" + source + "' not found next to the spec nor in " +
                         data_dir.lexically_normal().string() + " (set MESHDIFF_DATA)");
    };

    std::set<std::string> names;
    const json& datasets = r.array_at(root, "datasets", true);
    for (std::size_t i = 0; i < datasets.size(); ++i) {
        const std::string path = "$.datasets[" + std::to_string(i) + "]";
        const json& d = datasets[i];
        StudyDataset ds;
        std::string source;
        if (d.is_string()) {
            source = r.string_at(d, path);
        } else if (d.is_object()) {
            r.only_keys(d, path, {"name", "mesh"});
            if (!d.contains("mesh"))
                r.fail(path, "missing \"mesh\"");
            source = r.string_at(d["mesh"], path + ".mesh");
            if (d.contains("name"))
                ds.name = r.string_at(d["name"], path + ".name");
        } else {
            r.fail(path, "expected a mesh path or {\"name\", \"mesh\"}");
        }
        if (ds.name.empty()) {
            ds.name = is_uri(source) ? source : fs::path(source).stem().string();
        }
        ds.source = resolve(source, d.is_object() ? path + ".mesh" : path);
        if (!names.insert(ds.name).second)
            r.fail(path, "dataset name '" + ds.name + "' repeated");
        spec.datasets.push_back(ds);
    }

    names.clear();
    const json& methods = r.array_at(root, "methods", !root.contains("precomputed"));
    for (std::size_t i = 0; i < methods.size(); ++i) {
        const std::string path = "$.methods[" + std::to_string(i) + "]";
        const json& m = methods[i];
        StudyMethod sm;
        const json* params = nullptr;
        if (m.is_string()) {
            sm.id = r.string_at(m, path);
        } else if (m.is_object()) {
            r.only_keys(m, path, {"id", "label", "params"});
            if (!m.contains("id"))
                r.fail(path, "missing \"id\"");
            sm.id = r.string_at(m["id"], path + ".id");
            if (m.contains("label"))
                sm.label = r.string_at(m["label"], path + ".label");
            if (m.contains("params"))
                params = &m["params"];
        } else {
            r.fail(path, "expected a simplifier id or {\"id\", \"label\", \"params\"}");
        }
        const ComponentInfo* info = registry.try_find(ComponentKind::Simplifier, sm.id);
        if (!info) {
            std::string known;
            for (const auto* c : registry.components(ComponentKind::Simplifier)) {
                known += (known.empty() ? "" : ", ") + std::string(c->short_name());
            }
            r.fail(m.is_object() ? path + ".id" : path,
                   "no simplifier '" + sm.id + "' (known: " + known + ")");
        }
        sm.id = info->id;
        if (sm.label.empty())
            sm.label = std::string(info->short_name());
        if (params)
            sm.params = r.params_at(*params, path + ".params", *info);
        if (!names.insert(sm.label).second) {
            r.fail(path, "method label '" + sm.label + "' repeated (give each a \"label\")");
        }
        spec.methods.push_back(sm);
    }

    const json& levels = r.array_at(root, "levels", !spec.methods.empty());
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const std::string path = "$.levels[" + std::to_string(i) + "]";
        const json& l = levels[i];
        if (!l.is_object() || l.size() < 1) {
            r.fail(path, "expected {\"faces\": N}, {\"ratio\": R} or {\"max_error\": E}");
        }
        r.only_keys(l, path, {"faces", "ratio", "max_error", "label"});
        StudyLevel level;
        const int given =
            int(l.contains("faces")) + int(l.contains("ratio")) + int(l.contains("max_error"));
        if (given != 1)
            r.fail(path, "give exactly one of faces, ratio and max_error");
        if (l.contains("faces")) {
            const double f = r.number_at(l["faces"], path + ".faces");
            if (f < 1 || f != std::floor(f))
                r.fail(path + ".faces", "expected a count >= 1");
            level.target = {SimplifyTarget::Kind::FaceCount, f};
        } else if (l.contains("ratio")) {
            const double v = r.number_at(l["ratio"], path + ".ratio");
            if (!(v > 0 && v <= 1))
                r.fail(path + ".ratio", "expected a ratio in (0, 1]");
            level.target = {SimplifyTarget::Kind::Ratio, v};
        } else {
            const json& e = l["max_error"];
            try {
                level.target =
                    parse_max_error(e.is_string() ? e.get<std::string>() : r.param_text(e, path));
            } catch (const ParamError& err) {
                r.fail(path + ".max_error", err.what());
            }
            if (level.target.value < 0)
                r.fail(path + ".max_error", "expected >= 0");
        }
        level.label = l.contains("label") ? r.string_at(l["label"], path + ".label")
                                          : level_label(level.target);
        spec.levels.push_back(level);
    }

    const json& metrics = r.array_at(root, "metrics", false);
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        const std::string path = "$.metrics[" + std::to_string(i) + "]";
        const json& m = metrics[i];
        std::string id;
        const json* params = nullptr;
        if (m.is_string()) {
            id = r.string_at(m, path);
        } else if (m.is_object()) {
            r.only_keys(m, path, {"id", "params"});
            if (!m.contains("id"))
                r.fail(path, "missing \"id\"");
            id = r.string_at(m["id"], path + ".id");
            if (m.contains("params"))
                params = &m["params"];
        } else {
            r.fail(path, "expected a metric id or {\"id\", \"params\"}");
        }
        const ComponentInfo* info = registry.try_find(ComponentKind::Metric, id);
        if (!info)
            r.fail(m.is_object() ? path + ".id" : path, "no metric '" + id + "'");
        spec.metrics.push_back(info->id);
        if (params) {
            for (auto& [k, v] : r.params_at(*params, path + ".params", *info)) {
                spec.metric_params[k] = v;
            }
        }
    }

    const json& pre = r.array_at(root, "precomputed", false);
    for (std::size_t i = 0; i < pre.size(); ++i) {
        const std::string path = "$.precomputed[" + std::to_string(i) + "]";
        const json& p = pre[i];
        if (!p.is_object())
            r.fail(path, "expected {\"dataset\", \"method\", \"level\", \"mesh\"}");
        r.only_keys(p, path, {"dataset", "method", "level", "mesh"});
        for (const char* k : {"dataset", "mesh"}) {
            if (!p.contains(k))
                r.fail(path, std::string("missing \"") + k + "\"");
        }
        StudyPrecomputed sp;
        sp.dataset = r.string_at(p["dataset"], path + ".dataset");
        if (std::none_of(spec.datasets.begin(), spec.datasets.end(),
                         [&](const StudyDataset& d) { return d.name == sp.dataset; })) {
            r.fail(path + ".dataset", "no dataset named '" + sp.dataset + "'");
        }
        sp.method = p.contains("method") ? r.string_at(p["method"], path + ".method")
                                         : std::string("precomputed");
        const std::string mesh = r.string_at(p["mesh"], path + ".mesh");
        sp.level = p.contains("level") ? r.string_at(p["level"], path + ".level")
                                       : fs::path(mesh).stem().string();
        sp.source = resolve(mesh, path + ".mesh");
        spec.precomputed.push_back(sp);
    }
    if (spec.methods.empty() && spec.precomputed.empty()) {
        r.fail("$", "nothing to compare: give \"methods\" and \"levels\", or \"precomputed\"");
    }

    if (root.contains("images")) {
        const json& im = root["images"];
        if (im.is_boolean()) {
            spec.images.enabled = im.get<bool>();
        } else if (im.is_object()) {
            r.only_keys(im, "$.images", {"enabled", "size", "view", "mapping", "range"});
            if (im.contains("range")) {
                // One rule for every figure, or rules by field or metric name ("*": the rest).
                auto rule = [&](const json& v, const std::string& path) {
                    const std::string text = r.string_at(v, path);
                    try {
                        (void)parse_range_rule(text);
                    } catch (const ParamError& e) {
                        r.fail(path, e.what());
                    }
                    return text;
                };
                const json& rg = im["range"];
                if (rg.is_object()) {
                    for (const auto& [k, v] : rg.items()) {
                        const std::string text = rule(v, "$.images.range." + k);
                        (k == "*" ? spec.images.range : spec.images.ranges[k]) = text;
                    }
                } else {
                    spec.images.range = rule(rg, "$.images.range");
                }
            }
            if (im.contains("enabled")) {
                if (!im["enabled"].is_boolean())
                    r.fail("$.images.enabled", "expected a boolean");
                spec.images.enabled = im["enabled"].get<bool>();
            }
            auto pair = [&](const char* key, double lo, double hi) {
                const std::string path = std::string("$.images.") + key;
                const json& a = im[key];
                if (!a.is_array() || a.size() != 2)
                    r.fail(path, "expected [a, b]");
                const double x = r.number_at(a[0], path + "[0]");
                const double y = r.number_at(a[1], path + "[1]");
                if (x < lo || x > hi || y < lo || y > hi) {
                    r.fail(path, "values out of range [" + std::to_string(lo) + ", " +
                                     std::to_string(hi) + "]");
                }
                return std::pair{x, y};
            };
            if (im.contains("size")) {
                const auto [w, h] = pair("size", 64, 4096);
                spec.images.width = static_cast<int>(w);
                spec.images.height = static_cast<int>(h);
            }
            if (im.contains("view")) {
                std::tie(spec.images.azimuth, spec.images.elevation) = pair("view", -360, 360);
            }
            if (im.contains("mapping")) {
                const std::string m = r.string_at(im["mapping"], "$.images.mapping");
                const ComponentInfo* info = registry.try_find(ComponentKind::Mapping, m);
                if (!info)
                    r.fail("$.images.mapping", "no mapping '" + m + "'");
                spec.images.mapping = info->id;
            }
        } else {
            r.fail("$.images", "expected true, false or an object");
        }
    }
    return spec;
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
#include "meshdiff/engine/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/version.h"
#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/summary.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/engine/plot.h"
#include "meshdiff/engine/study_images.h"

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
                 "metrics", "precomputed", "images"});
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
            r.only_keys(im, "$.images", {"enabled", "size", "view", "mapping"});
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

namespace {

// ---- cache keys ---------------------------------------------------------------------------

//! FNV-1a, 64 bit: a content hash for cache keys (not a security boundary).
struct Hasher
{
    std::uint64_t h = 1469598103934665603ull;
    void bytes(const void* data, std::size_t n)
    {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    }
    void text(const std::string& s)
    {
        const std::uint64_t n = s.size();
        bytes(&n, sizeof n);
        bytes(s.data(), s.size());
    }
    std::string hex() const
    {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

void hash_mesh(Hasher& h, const TriangleMesh& m)
{
    h.bytes(m.positions.data(), m.positions.size() * sizeof(Vec3));
    h.bytes(m.faces.data(), m.faces.size() * sizeof(Face));
}

std::string overrides_text(const ParamOverrides& p)
{
    std::string s;
    for (const auto& [k, v] : p) s += k + "=" + v + ";";
    return s;
}

//! The id, version and every effective parameter of a component, defaults included: a plugin
//! update or a changed default must miss the cache, not reuse results made by the old code.
std::string component_text(Registry& reg, ComponentKind kind, const std::string& name,
                           const ParamOverrides& overrides)
{
    const ComponentInfo& info = reg.find(kind, name);
    std::string s = info.id + "@" + info.version;
    for (const auto& [k, v] : Registry::params_for(info, overrides).values()) {
        std::visit([&](const auto& x) { s += ";" + k + "=" + json(x).dump(); }, v);
    }
    return s;
}

json read_json_file(const fs::path& p)
{
    return json::parse(read_file(p));
}

// ---- table helpers ------------------------------------------------------------------------

std::string fmt_num(double v, const char* format = "%.4g")
{
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

void flatten_numbers(const json& j, const std::string& prefix,
                     std::vector<std::pair<std::string, double>>& out)
{
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            if (k == "histogram" || k == "warnings")
                continue;
            flatten_numbers(v, prefix.empty() ? k : prefix + "." + k, out);
        }
    } else if (j.is_number()) {
        out.emplace_back(prefix, j.get<double>());
    } else if (j.is_null()) {
        out.emplace_back(prefix, std::nan(""));
    }
}

std::string csv_text(const std::string& s)
{
    if (s.find_first_of(",\"\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string html_escape(const std::string& s)
{
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&':
                o += "&amp;";
                break;
            case '<':
                o += "&lt;";
                break;
            case '>':
                o += "&gt;";
                break;
            case '"':
                o += "&quot;";
                break;
            default:
                o += c;
        }
    }
    return o;
}

//! One table as rows of cells; rendered to Markdown and to HTML from the same data.
struct Table
{
    std::string title;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    std::string markdown() const
    {
        std::string s = "#### " + title + "\n\n|";
        for (const auto& h : header) s += " " + h + " |";
        s += "\n|";
        for (std::size_t i = 0; i < header.size(); ++i) s += i ? " ---: |" : " --- |";
        s += "\n";
        for (const auto& r : rows) {
            s += "|";
            for (const auto& c : r) s += " " + c + " |";
            s += "\n";
        }
        return s + "\n";
    }
    std::string html() const
    {
        std::string s = "<h4>" + html_escape(title) + "</h4>\n<table>\n<tr>";
        for (const auto& h : header) s += "<th>" + html_escape(h) + "</th>";
        s += "</tr>\n";
        for (const auto& r : rows) {
            s += "<tr>";
            for (const auto& c : r) s += "<td>" + html_escape(c) + "</td>";
            s += "</tr>\n";
        }
        return s + "</table>\n";
    }
};

//! One declared column of one metric, as the tables read it from every row's report.
struct DeclaredColumn
{
    std::string metric;  //!< id
    MetricColumn column;
};

//! The columns `pick` selects from what the metrics of `rows` declared, in the order the
//! metrics first appear (registry order), each once.
template <class Pick>
std::vector<DeclaredColumn> declared_columns(const std::vector<const StudyRow*>& rows, Pick pick)
{
    std::vector<DeclaredColumn> out;
    for (const StudyRow* r : rows) {
        for (const MetricReport& m : r->report.metrics) {
            for (const MetricColumn& c : pick(m)) {
                const bool seen = std::any_of(out.begin(), out.end(), [&](const DeclaredColumn& d) {
                    return d.metric == m.id && d.column.path == c.path;
                });
                if (!seen) {
                    out.push_back({m.id, c});
                }
            }
        }
    }
    return out;
}

std::optional<double> column_value(const StudyRow& r, const DeclaredColumn& c)
{
    const MetricReport* m = r.report.metric(c.metric);
    return m ? m->value(c.column.path) : std::nullopt;
}

std::vector<const StudyRow*> row_pointers(const std::vector<StudyRow>& rows)
{
    std::vector<const StudyRow*> out;
    for (const auto& r : rows) out.push_back(&r);
    return out;
}

Table quality_table(const StudyGroup& g)
{
    Table t;
    t.title = g.dataset + ", " + g.level + ": metrics per method (Tables 1 and 3)";
    t.header = {"method", "faces", "time (s)", "reported error"};
    const auto columns =
        declared_columns(g.rows, [](const MetricReport& m) { return m.declared.quality; });
    for (const DeclaredColumn& c : columns) t.header.push_back(c.column.label);
    for (const StudyRow* r : g.rows) {
        std::vector<std::string> row = {r->method, std::to_string(r->faces),
                                        fmt_num(r->time_s, "%.3g"), fmt_num(r->reported_error)};
        for (const DeclaredColumn& c : columns) row.push_back(format_value(column_value(*r, c)));
        t.rows.push_back(std::move(row));
    }
    return t;
}

//! Paper Table 2: every declared measure of the simplified mesh with its change, and the
//! reference's values in the first row.
Table measure_table(const StudyGroup& g)
{
    Table t;
    t.title = g.dataset + ", " + g.level + ": area and volume (Table 2)";
    t.header = {"method"};
    std::vector<std::pair<std::string, MetricMeasure>> measures;  // metric id, measure
    for (const StudyRow* r : g.rows) {
        for (const MetricReport& m : r->report.metrics) {
            for (const MetricMeasure& x : m.declared.measures) {
                if (std::none_of(measures.begin(), measures.end(), [&](const auto& y) {
                        return y.first == m.id && y.second.key == x.key;
                    })) {
                    measures.emplace_back(m.id, x);
                    t.header.push_back(x.label);
                    t.header.push_back(x.label + " change %");
                }
            }
        }
    }
    if (measures.empty() || g.rows.empty())
        return t;
    auto row_of = [&](const StudyRow& r, const std::string& name, bool reference) {
        // The "other" side of the report is the simplified mesh when BASE is the reference.
        const char* side = (r.reference_is_base != reference) ? "other" : "base";
        std::vector<std::string> row = {name};
        for (const auto& [id, x] : measures) {
            const MetricReport* m = r.report.metric(id);
            row.push_back(format_value(m ? m->value(x.key + "." + side) : std::nullopt));
            row.push_back(reference ? ""
                                    : format_value(m ? m->value(x.key + ".change_pct")
                                                     : std::nullopt,
                                                   "%+.3f"));
        }
        return row;
    };
    t.rows.push_back(row_of(*g.rows.front(), "reference", true));
    for (const StudyRow* r : g.rows) t.rows.push_back(row_of(*r, r->method, false));
    return t;
}

//! Per dataset: one row per method and level, for error against face count, with the quality
//! columns of every metric that declares a plotted error.
std::vector<Table> error_by_faces_tables(const std::vector<StudyRow>& rows)
{
    std::vector<Table> out;
    std::vector<std::string> datasets;
    for (const auto& r : rows) {
        if (std::find(datasets.begin(), datasets.end(), r.dataset) == datasets.end()) {
            datasets.push_back(r.dataset);
        }
    }
    const auto columns = declared_columns(row_pointers(rows), [](const MetricReport& m) {
        return m.declared.plot.empty() ? std::vector<MetricColumn>{} : m.declared.quality;
    });
    for (const auto& d : datasets) {
        Table t;
        t.title = d + ": error against face count";
        t.header = {"method", "level", "faces", "time (s)", "reported error"};
        for (const DeclaredColumn& c : columns) t.header.push_back(c.column.label);
        for (const auto& r : rows) {
            if (r.dataset != d)
                continue;
            std::vector<std::string> row = {r.method, r.level, std::to_string(r.faces),
                                            fmt_num(r.time_s, "%.3g"), fmt_num(r.reported_error)};
            for (const DeclaredColumn& c : columns) row.push_back(format_value(column_value(r, c)));
            t.rows.push_back(std::move(row));
        }
        std::stable_sort(t.rows.begin(), t.rows.end(),
                         [](const auto& a, const auto& b) { return a[0] < b[0]; });
        out.push_back(std::move(t));
    }
    return out;
}

//! The error a study plots: the declared plot column of the lowest rank with a value.
double plotted_error(const StudyRow& r, std::string& name)
{
    int best = std::numeric_limits<int>::max();
    double value = std::nan("");
    name = "";
    for (const MetricReport& m : r.report.metrics) {
        for (const MetricColumn& c : m.declared.plot) {
            const auto v = m.value(c.path);
            if (v && m.declared.plot_rank < best) {
                best = m.declared.plot_rank;
                value = *v;
                name = c.label;
            }
        }
    }
    return value;
}

}  // namespace

std::vector<StudyGroup> study_groups(const std::vector<StudyRow>& rows)
{
    std::vector<StudyGroup> g;
    for (const auto& r : rows) {
        auto it = std::find_if(g.begin(), g.end(), [&](const StudyGroup& x) {
            return x.dataset == r.dataset && x.level == r.level;
        });
        if (it == g.end()) {
            g.push_back({r.dataset, r.level, {}});
            it = g.end() - 1;
        }
        it->rows.push_back(&r);
    }
    return g;
}

std::string study_csv(const std::vector<StudyRow>& rows)
{
    std::vector<std::string> columns;
    std::vector<std::vector<std::pair<std::string, double>>> values(rows.size());
    std::set<std::string> seen;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        flatten_numbers(to_json(rows[i].report)["metrics"], "", values[i]);
        for (const auto& [k, v] : values[i]) {
            if (seen.insert(k).second)
                columns.push_back(k);
        }
    }
    std::string s =
        "dataset,method,method_id,level,target,faces,vertices,time_s,reported_error,"
        "compressed_bytes";
    for (const auto& c : columns) s += "," + csv_text(c);
    s += "\n";
    char buf[64];
    auto num = [&](double v) {
        if (!std::isfinite(v))
            return std::string();
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return std::string(buf);
    };
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const StudyRow& r = rows[i];
        s += csv_text(r.dataset) + "," + csv_text(r.method) + "," + csv_text(r.method_id) + "," +
             csv_text(r.level) + "," + csv_text(r.target.is_null() ? "" : r.target.dump()) + "," +
             std::to_string(r.faces) + "," + std::to_string(r.vertices) + "," + num(r.time_s) +
             "," + num(r.reported_error) + "," + std::to_string(r.compressed_bytes);
        std::map<std::string, double> by_key(values[i].begin(), values[i].end());
        for (const auto& c : columns) {
            const auto it = by_key.find(c);
            s += "," + (it == by_key.end() ? std::string() : num(it->second));
        }
        s += "\n";
    }
    return s;
}

std::string study_tables_markdown(const StudySpec& spec, const std::vector<StudyRow>& rows)
{
    std::string s = "# " + spec.name + "\n\n";
    if (!spec.description.empty())
        s += spec.description + "\n\n";
    s += "meshdiff " + std::string(version()) + ", seed " + std::to_string(spec.seed) +
         ", BASE = " + (spec.base == "reference" ? "the reference mesh" : "the simplified mesh") +
         ". Lengths in mesh units; curvature columns are the per-vertex difference fields.\n\n";
    for (const StudyGroup& g : study_groups(rows)) {
        s += "### " + g.dataset + " — " + g.level + "\n\n";
        s += quality_table(g).markdown();
        const Table av = measure_table(g);
        if (!av.rows.empty())
            s += av.markdown();
    }
    s += "### Error against face count\n\n";
    for (const Table& t : error_by_faces_tables(rows)) s += t.markdown();
    return s;
}

namespace {

struct Combination
{
    const StudyDataset* dataset;
    const StudyMethod* method = nullptr;  // null for precomputed
    const StudyLevel* level = nullptr;    // null for precomputed
    const StudyPrecomputed* precomputed = nullptr;
};

void write_index_html(const StudySpec& spec, const std::vector<StudyRow>& rows,
                      const std::vector<StudyFigure>& figures,
                      const std::vector<std::string>& plots, const fs::path& out)
{
    std::string h =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
        html_escape(spec.name) +
        " — meshdiff study</title>\n<style>\n"
        "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;margin:2em;max-width:1400px}\n"
        "table{border-collapse:collapse;margin-bottom:1.5em;font-size:0.9em}\n"
        "th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}\n"
        "th{background:#eee}td:first-child{text-align:left}\n"
        "figure{display:inline-block;margin:0.5em;vertical-align:top}\n"
        "figure img{max-width:640px;border:1px solid #ccc}\n"
        "figcaption{font-size:0.85em;max-width:640px}\n</style>\n</head>\n<body>\n<h1>" +
        html_escape(spec.name) + "</h1>\n";
    if (!spec.description.empty())
        h += "<p>" + html_escape(spec.description) + "</p>\n";
    h += "<p>meshdiff " + std::string(version()) + ", seed " + std::to_string(spec.seed) +
         ". Data: <a href=\"results.csv\">results.csv</a>, <a "
         "href=\"tables.md\">tables.md</a>.</p>\n";
    for (const StudyGroup& g : study_groups(rows)) {
        h += "<h2>" + html_escape(g.dataset + " — " + g.level) + "</h2>\n";
        h += quality_table(g).html();
        const Table av = measure_table(g);
        if (!av.rows.empty())
            h += av.html();
        for (const StudyFigure& f : figures) {
            if (f.dataset != g.dataset || f.level != g.level)
                continue;
            h += "<figure><img src=\"" + html_escape(f.path) + "\" alt=\"" +
                 html_escape(f.caption) + "\"><figcaption>" + html_escape(f.caption) +
                 "</figcaption></figure>\n";
        }
    }
    h += "<h2>Error against face count and time</h2>\n";
    for (const Table& t : error_by_faces_tables(rows)) h += t.html();
    for (const auto& p : plots) {
        h += "<figure><img src=\"" + html_escape(p) + "\" alt=\"" + html_escape(p) +
             "\"></figure>\n";
    }
    // Marks the page once every picture has loaded, so a headless browser can check it.
    h += "<script>\nwindow.addEventListener('load', function () {\n"
         "  var imgs = document.images, ok = 0;\n"
         "  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > "
         "0) ++ok;\n"
         "  document.body.setAttribute('data-images-loaded', ok + '/' + imgs.length);\n"
         "});\n</script>\n</body>\n</html>\n";
    write_file_atomic(out, h);
}

}  // namespace

StudyOutput run_study(Registry& reg, const StudySpec& spec, const fs::path& out_dir, int threads,
                      bool quiet, std::ostream& log, Progress& progress)
{
    fs::create_directories(out_dir / "cache");
    std::vector<Combination> combos;
    for (const auto& d : spec.datasets) {
        for (const auto& l : spec.levels) {
            for (const auto& m : spec.methods) combos.push_back({&d, &m, &l, nullptr});
        }
        for (const auto& p : spec.precomputed) {
            if (p.dataset == d.name)
                combos.push_back({&d, nullptr, nullptr, &p});
        }
    }

    // Load each reference once; the combinations share them read-only.
    std::vector<TriangleMesh> references(spec.datasets.size());
    std::vector<std::string> reference_hash(spec.datasets.size());
    for (std::size_t i = 0; i < spec.datasets.size(); ++i) {
        references[i] = load_mesh(reg, spec.datasets[i].source, {}, progress);
        Hasher h;
        hash_mesh(h, references[i]);
        reference_hash[i] = h.hex();
    }
    auto dataset_index = [&](const StudyDataset* d) {
        return static_cast<std::size_t>(d - spec.datasets.data());
    };
    // Components are created before the parallel loop (creation is once-only anyway).
    for (const auto& m : spec.methods) reg.simplifier(reg.find(ComponentKind::Simplifier, m.id));

    std::vector<StudyRow> rows(combos.size());
    std::atomic<std::size_t> done{0};
    std::mutex log_mutex;
    const auto start = std::chrono::steady_clock::now();
    auto report_progress = [&] {
        const std::size_t n = ++done;
        if (quiet)
            return;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double left =
            elapsed / static_cast<double>(n) * static_cast<double>(combos.size() - n);
        std::lock_guard lock(log_mutex);
        log << "study: " << n << "/" << combos.size() << " combinations done, "
            << fmt_num(elapsed, "%.1f") << " s elapsed, ~" << fmt_num(left, "%.0f") << " s left\n";
        log.flush();
    };

    ParamOverrides metric_overrides = spec.metric_params;
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(std::size_t{0}, combos.size(), [&](std::size_t i) {
            const Combination& c = combos[i];
            const std::size_t di = dataset_index(c.dataset);
            const TriangleMesh& reference = references[di];
            StudyRow& row = rows[i];
            row.dataset = c.dataset->name;
            TriangleMesh simplified;
            std::string simplified_hash;
            if (c.precomputed) {
                row.method = c.precomputed->method;
                row.method_id = "precomputed";
                row.level = c.precomputed->level;
                simplified = load_mesh(reg, c.precomputed->source);
                row.mesh_path = c.precomputed->source;
                Hasher h;
                hash_mesh(h, simplified);
                simplified_hash = h.hex();
            } else {
                row.method = c.method->label;
                row.method_id = c.method->id;
                row.level = c.level->label;
                Hasher h;
                h.text(reference_hash[di]);
                h.text(c.method->id);
                h.text(overrides_text(c.method->params));
                h.text(
                    component_text(reg, ComponentKind::Simplifier, c.method->id, c.method->params));
                h.text(std::to_string(static_cast<int>(c.level->target.kind)) + ":" +
                       fmt_num(c.level->target.value, "%.17g") +
                       (c.level->target.percent_of_diagonal ? "%" : ""));
                h.text(std::string(version()));
                simplified_hash = h.hex();
                const fs::path mesh_path = out_dir / "cache" / (simplified_hash + ".ply");
                const fs::path summary_path = out_dir / "cache" / (simplified_hash + ".json");
                json summary;
                if (fs::exists(mesh_path) && fs::exists(summary_path)) {
                    simplified = load_mesh(reg, mesh_path.string());
                    summary = read_json_file(summary_path);
                    row.simplify_cached = true;
                } else {
                    Progress none;
                    SimplifyRun run = run_simplify(reg, reference, c.dataset->source, c.method->id,
                                                   c.level->target, c.method->params, none);
                    simplified = std::move(run.result.mesh);
                    summary = run.summary;
                    save_mesh(reg, simplified, mesh_path);
                    write_file_atomic(summary_path, summary.dump(2) + "\n");
                }
                row.mesh_path = mesh_path;
                row.target = summary["target"];
                row.time_s = summary["time_s"].get<double>();
                row.reported_error = summary["reported_error"].get<double>();
                row.compressed_bytes = summary["compressed_bytes"].get<std::uint64_t>();
                row.warnings = summary["warnings"].get<std::vector<std::string>>();
            }
            row.faces = simplified.n_faces();
            row.vertices = simplified.n_vertices();

            const bool ref_base = spec.base == "reference";
            row.reference_is_base = ref_base;
            Hasher h;
            h.text(reference_hash[di]);
            h.text(simplified_hash);
            h.text(spec.base);
            for (const auto& m : spec.metrics) h.text(m);
            h.text(overrides_text(metric_overrides));
            if (spec.metrics.empty()) {
                for (const ComponentInfo* info : reg.components(ComponentKind::Metric)) {
                    h.text(component_text(reg, ComponentKind::Metric, info->id, metric_overrides));
                }
            }
            for (const auto& m : spec.metrics) {
                h.text(component_text(reg, ComponentKind::Metric, m, metric_overrides));
            }
            h.text(std::to_string(spec.seed));
            h.text(std::string(version()));
            const fs::path report_path = out_dir / "cache" / (h.hex() + ".report.json");
            const fs::path fields_path = out_dir / "cache" / (h.hex() + ".fields.ply");
            row.fields_path = fields_path;
            if (fs::exists(report_path) && fs::exists(fields_path)) {
                row.report = report_from_json(read_json_file(report_path));
                declare_contributions(reg, row.report, metric_overrides);
                row.compare_cached = true;
            } else {
                CompareSettings cs;
                cs.base = ref_base ? c.dataset->source : row.mesh_path.string();
                cs.other = ref_base ? row.mesh_path.string() : c.dataset->source;
                cs.metrics = spec.metrics;
                cs.overrides = metric_overrides;
                cs.seed = spec.seed;
                cs.threads = 1;  // the combinations are the parallel loop
                Progress none;
                CompareOutput out = ref_base ? compare_meshes(reg, reference, simplified, cs, none)
                                             : compare_meshes(reg, simplified, reference, cs, none);
                row.report = std::move(out.report);
                TriangleMesh fields = std::move(out.base);
                for (const auto& f : out.vertex_fields) fields.set_vertex_field(f.name, f.values);
                save_mesh(reg, fields, fields_path);
                write_file_atomic(report_path, to_json(row.report).dump(2) + "\n");
            }
            report_progress();
        });
    });

    StudyOutput out;
    out.rows = std::move(rows);
    write_file_atomic(out_dir / "results.csv", study_csv(out.rows));
    write_file_atomic(out_dir / "tables.md", study_tables_markdown(spec, out.rows));
    out.files = {"results.csv", "tables.md"};

    // Plots: error against face count and against time, one line per method, per dataset.
    std::vector<std::string> plots;
    fs::create_directories(out_dir / "plots");
    std::vector<std::string> datasets;
    for (const auto& d : spec.datasets) datasets.push_back(d.name);
    for (const auto& d : datasets) {
        for (const bool by_time : {false, true}) {
            Plot p;
            std::string error_name;
            for (const auto& r : out.rows) {
                if (r.dataset != d)
                    continue;
                const double e = plotted_error(r, error_name);
                const double x = by_time ? r.time_s : static_cast<double>(r.faces);
                if (!std::isfinite(e) || (by_time && !(x > 0)))
                    continue;
                auto it = std::find_if(p.series.begin(), p.series.end(),
                                       [&](const PlotSeries& s) { return s.name == r.method; });
                if (it == p.series.end()) {
                    p.series.push_back({r.method, {}});
                    it = p.series.end() - 1;
                }
                it->points.emplace_back(x, e);
            }
            if (p.series.empty())
                continue;
            for (auto& s : p.series) std::sort(s.points.begin(), s.points.end());
            p.title = d + ": error against " + (by_time ? "simplification time" : "face count");
            p.x_label = by_time ? "time (s)" : "faces";
            p.y_label = error_name.empty() ? "error" : error_name;
            p.log_x = true;
            p.log_y = true;
            const std::string stem =
                "plots/" + file_stem(d) + (by_time ? "_error_time" : "_error_faces");
            write_file_atomic(out_dir / (stem + ".svg"), plot_svg(p));
            write_plot_png(p, out_dir / (stem + ".png"));
            plots.push_back(stem + ".png");
            out.files.push_back(stem + ".svg");
            out.files.push_back(stem + ".png");
        }
    }

    std::vector<StudyFigure> figures;
    if (spec.images.enabled) {
        try {
            figures = write_study_images(reg, spec, out.rows, out_dir);
        } catch (const render::GraphicsError& e) {
            // Tables without pictures are still worth having on a machine without EGL.
            log << "study: warning: no figures: " << e.what() << "\n";
        }
        for (const auto& f : figures) out.files.push_back(f.path);
    }
    write_index_html(spec, out.rows, figures, plots, out_dir / "index.html");
    out.files.push_back("index.html");
    return out;
}

}  // namespace meshdiff::engine

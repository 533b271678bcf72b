// SPDX-License-Identifier: MIT
#include "meshdiff/engine/report.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "meshdiff/errors.h"

namespace meshdiff::engine {

using json = nlohmann::ordered_json;

namespace {

//! The numbers of a Stats, by their JSON names, in this order.
constexpr std::string_view stat_names[] = {
    "min",   "max",      "mean",     "rms", "stddev", "median", "p95", "p99", "area_weighted_mean",
    "count", "overflow", "nonfinite"};

std::optional<double> stat_value(const Stats& s, std::string_view name)
{
    const double numbers[] = {s.min,
                              s.max,
                              s.mean,
                              s.rms,
                              s.stddev,
                              s.median,
                              s.p95,
                              s.p99,
                              s.area_weighted_mean,
                              double(s.count),
                              double(s.overflow),
                              double(s.nonfinite)};
    static_assert(std::size(numbers) == std::size(stat_names));
    for (std::size_t i = 0; i < std::size(stat_names); ++i) {
        if (stat_names[i] == name) {
            // A Stats over no values has no numbers but its counts (DESIGN §3).
            const bool count = i >= 9;
            if ((s.count == 0 && !count) || !std::isfinite(numbers[i])) {
                return std::nullopt;
            }
            return numbers[i];
        }
    }
    return std::nullopt;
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

[[noreturn]] void malformed(const std::string& where)
{
    throw InvalidInputError("report: " + where + " is missing or of the wrong type");
}

double read_number(const json& j, const std::string& where)
{
    if (j.is_null()) {
        return std::nan("");
    }
    if (!j.is_number()) {
        malformed(where);
    }
    return j.get<double>();
}

const json& member(const json& j, const char* key, const std::string& where)
{
    if (!j.is_object() || !j.contains(key)) {
        malformed(where + "." + key);
    }
    return j[key];
}

Stats stats_from_json(const json& j, const std::string& where)
{
    Stats s;
    s.count = member(j, "count", where).get<std::size_t>();
    for (auto [key, dest] : {std::pair{"min", &s.min},
                             {"max", &s.max},
                             {"mean", &s.mean},
                             {"rms", &s.rms},
                             {"stddev", &s.stddev},
                             {"median", &s.median},
                             {"p95", &s.p95},
                             {"p99", &s.p99},
                             {"area_weighted_mean", &s.area_weighted_mean}}) {
        *dest = read_number(member(j, key, where), where + "." + key);
    }
    s.overflow = member(j, "overflow", where).get<std::size_t>();
    s.nonfinite = member(j, "nonfinite", where).get<std::size_t>();
    const json& h = member(j, "histogram", where);
    for (const json& e : member(h, "edges", where + ".histogram")) {
        s.histogram.edges.push_back(read_number(e, where + ".histogram.edges"));
    }
    s.histogram.counts = member(h, "counts", where + ".histogram").get<std::vector<std::size_t>>();
    return s;
}

void metric_from_json(const json& j, const std::string& prefix, MetricReport& m,
                      const std::string& where)
{
    for (const auto& [k, v] : j.items()) {
        const std::string path = prefix.empty() ? k : prefix + "." + k;
        if (prefix.empty() && k == "warnings") {
            m.warnings = v.get<std::vector<std::string>>();
        } else if (v.is_object() && v.contains("histogram")) {
            m.stats.emplace_back(path, stats_from_json(v, where + "." + path));
        } else if (v.is_object()) {
            metric_from_json(v, path, m, where);
        } else {
            m.scalars.emplace_back(path, read_number(v, where + "." + path));
        }
    }
}

std::vector<MetricReport> metrics_from_json(const json& j, const std::vector<std::string>& ids,
                                            const std::string& where)
{
    std::vector<MetricReport> out;
    for (const std::string& id : ids) {
        const std::string key = id.substr(id.find('.') + 1);
        MetricReport m;
        m.id = id;
        m.key = key;
        metric_from_json(member(j, key.c_str(), where), "", m, where + "." + key);
        out.push_back(std::move(m));
    }
    return out;
}

Vec3 vec_from_json(const json& j, const std::string& where)
{
    if (!j.is_array() || j.size() != 3) {
        malformed(where);
    }
    return {read_number(j[0], where), read_number(j[1], where), read_number(j[2], where)};
}

MeshSummary summary_from_json(const json& j, const std::string& where)
{
    MeshSummary s;
    for (const auto& [k, v] : j.items()) {
        if (k == "path") {
            s.path = v.get<std::string>();
        } else if (k == "vertices") {
            s.vertices = v.get<std::size_t>();
        } else if (k == "faces") {
            s.faces = v.get<std::size_t>();
        } else if (k == "bbox_min") {
            s.box.min = vec_from_json(v, where + ".bbox_min");
        } else if (k == "bbox_max") {
            s.box.max = vec_from_json(v, where + ".bbox_max");
        } else if (k == "bbox_diagonal") {
        } else if (k == "source_polygons") {
            s.source_polygons = v.get<std::size_t>();
        } else if (k == "vertex_fields") {
            s.vertex_fields = v.get<std::vector<std::string>>();
        } else if (k == "has_normals") {
            s.has_normals = v.get<bool>();
        } else if (k == "has_colors") {
            s.has_colors = v.get<bool>();
        } else {
            s.measures.push_back({k, read_number(v, where + "." + k), v.is_number_integer()});
        }
    }
    return s;
}

}  // namespace

std::optional<double> MeshSummary::value(std::string_view key) const
{
    for (const SummaryValue& m : measures) {
        if (m.key == key) {
            return m.value;
        }
    }
    return std::nullopt;
}

const Stats* MetricReport::find_stats(std::string_view report_key) const
{
    for (const auto& [k, s] : stats) {
        if (k == report_key) {
            return &s;
        }
    }
    return nullptr;
}

std::optional<double> MetricReport::value(std::string_view path) const
{
    for (const auto& [k, v] : scalars) {
        if (k == path) {
            return std::isfinite(v) ? std::optional(v) : std::nullopt;
        }
    }
    const auto dot = path.rfind('.');
    if (dot == std::string_view::npos) {
        return std::nullopt;
    }
    const Stats* s = find_stats(path.substr(0, dot));
    return s ? stat_value(*s, path.substr(dot + 1)) : std::nullopt;
}

bool MetricReport::reports(std::string_view path) const
{
    auto scalar = [&](std::string_view p) {
        return std::any_of(scalars.begin(), scalars.end(),
                           [&](const auto& sc) { return sc.first == p; });
    };
    const std::string p(path);
    if (find_stats(path) || scalar(path) || (scalar(p + ".lower") && scalar(p + ".upper"))) {
        return true;
    }
    const auto dot = path.rfind('.');
    return dot != std::string_view::npos && find_stats(path.substr(0, dot)) &&
           std::find(std::begin(stat_names), std::end(stat_names), path.substr(dot + 1)) !=
               std::end(stat_names);
}

std::optional<Interval> MetricReport::interval(std::string_view path) const
{
    const std::string p(path);
    const auto lower = value(p + ".lower"), upper = value(p + ".upper");
    if (!lower || !upper) {
        return std::nullopt;
    }
    return Interval{*lower, *upper};
}

const MetricReport* Report::metric(std::string_view id_or_key) const
{
    for (const MetricReport& m : metrics) {
        if (m.id == id_or_key || m.key == id_or_key) {
            return &m;
        }
    }
    return nullptr;
}

json number(double v)
{
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json to_json(const Stats& s)
{
    // Statistics over zero values have no value, not 0 (DESIGN §3): null.
    const auto of = [&](double v) { return s.count == 0 ? json(nullptr) : number(v); };
    json j;
    j["count"] = s.count;
    j["min"] = of(s.min);
    j["max"] = of(s.max);
    j["mean"] = of(s.mean);
    j["rms"] = of(s.rms);
    j["stddev"] = of(s.stddev);
    j["median"] = of(s.median);
    j["p95"] = of(s.p95);
    j["p99"] = of(s.p99);
    j["area_weighted_mean"] = of(s.area_weighted_mean);
    j["overflow"] = s.overflow;
    j["nonfinite"] = s.nonfinite;
    json edges = json::array();
    for (double e : s.histogram.edges) {
        edges.push_back(number(e));
    }
    j["histogram"] = {{"edges", edges}, {"counts", s.histogram.counts}};
    return j;
}

json to_json(const MeshSummary& s)
{
    json j;
    j["path"] = s.path;
    j["vertices"] = s.vertices;
    j["faces"] = s.faces;
    for (const SummaryValue& m : s.measures) {
        j[m.key] = m.integer ? json(static_cast<long long>(m.value)) : number(m.value);
    }
    j["bbox_min"] = {s.box.min.x, s.box.min.y, s.box.min.z};
    j["bbox_max"] = {s.box.max.x, s.box.max.y, s.box.max.z};
    j["bbox_diagonal"] = s.box.diagonal();
    j["source_polygons"] = s.source_polygons;
    j["vertex_fields"] = s.vertex_fields;
    j["has_normals"] = s.has_normals;
    j["has_colors"] = s.has_colors;
    return j;
}

json to_json(const MetricReport& m)
{
    json obj = json::object();
    for (const auto& [key, stats] : m.stats) {
        obj[key] = to_json(stats);
    }
    for (const auto& [path, value] : m.scalars) {
        set_path(obj, path, number(value));
    }
    if (!m.warnings.empty()) {
        obj["warnings"] = m.warnings;
    }
    return obj;
}

json to_json(const Report& r)
{
    json report;
    report["tool"] = {{"name", "meshdiff"}, {"version", r.tool_version}};
    report["inputs"] = {{"base", to_json(r.base)}, {"other", to_json(r.other)}};
    json settings;
    settings["seed"] = r.settings.seed;
    settings["threads"] = r.settings.threads;
    settings["bins"] = r.settings.bins;
    settings["overflow_threshold"] = r.settings.overflow_threshold;
    settings["stats_exclude"] = r.settings.stats_exclude;
    settings["stats_excluded_vertices"] = {{"base", r.settings.stats_excluded_base},
                                           {"other", r.settings.stats_excluded_other}};
    settings["metrics"] = r.settings.metrics;
    json versions = json::object();
    for (const auto& [id, v] : r.settings.versions) {
        versions[id] = v;
    }
    settings["versions"] = versions;
    json params = json::object();
    for (const auto& [k, v] : r.settings.params) {
        std::visit([&](const auto& x) { params[k] = x; }, v);
    }
    settings["params"] = params;
    report["settings"] = settings;
    json metrics = json::object();
    for (const MetricReport& m : r.metrics) {
        metrics[m.key] = to_json(m);
    }
    if (!r.reverse.empty()) {
        json reverse = json::object();
        for (const MetricReport& m : r.reverse) {
            reverse[m.key] = to_json(m);
        }
        metrics["reverse"] = reverse;
    }
    report["metrics"] = metrics;
    json timings = json::object();
    for (const auto& [k, v] : r.timings) {
        timings[k] = v;
    }
    report["timings_s"] = timings;
    return report;
}

Report report_from_json(const json& j)
{
    Report r;
    r.tool_version = member(member(j, "tool", ""), "version", "tool").get<std::string>();
    const json& inputs = member(j, "inputs", "");
    r.base = summary_from_json(member(inputs, "base", "inputs"), "inputs.base");
    r.other = summary_from_json(member(inputs, "other", "inputs"), "inputs.other");
    const json& s = member(j, "settings", "");
    r.settings.seed = member(s, "seed", "settings").get<std::uint64_t>();
    r.settings.threads = member(s, "threads", "settings").get<int>();
    r.settings.bins = member(s, "bins", "settings").get<int>();
    // Reports written before these settings existed used the defaults.
    if (s.contains("stats_exclude")) {
        r.settings.stats_exclude = s["stats_exclude"].get<std::vector<std::string>>();
        const json& n = member(s, "stats_excluded_vertices", "settings");
        r.settings.stats_excluded_base = member(n, "base", "settings.stats_excluded_vertices");
        r.settings.stats_excluded_other = member(n, "other", "settings.stats_excluded_vertices");
    }
    if (s.contains("overflow_threshold")) {
        r.settings.overflow_threshold =
            read_number(s["overflow_threshold"], "settings.overflow_threshold");
    }
    r.settings.metrics = member(s, "metrics", "settings").get<std::vector<std::string>>();
    for (const auto& [id, v] : member(s, "versions", "settings").items()) {
        r.settings.versions.emplace_back(id, v.get<std::string>());
    }
    for (const auto& [k, v] : member(s, "params", "settings").items()) {
        if (v.is_boolean()) {
            r.settings.params.emplace_back(k, v.get<bool>());
        } else if (v.is_number_integer()) {
            r.settings.params.emplace_back(k, v.get<std::int64_t>());
        } else if (v.is_number()) {
            r.settings.params.emplace_back(k, v.get<double>());
        } else {
            r.settings.params.emplace_back(k, v.get<std::string>());
        }
    }
    const json& metrics = member(j, "metrics", "");
    r.metrics = metrics_from_json(metrics, r.settings.metrics, "metrics");
    if (metrics.contains("reverse")) {
        r.reverse = metrics_from_json(metrics["reverse"], r.settings.metrics, "metrics.reverse");
    }
    for (const auto& [k, v] : member(j, "timings_s", "").items()) {
        r.timings.emplace_back(k, read_number(v, "timings_s." + k));
    }
    return r;
}

}  // namespace meshdiff::engine

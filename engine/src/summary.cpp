// SPDX-License-Identifier: MIT
#include "meshdiff/engine/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meshdiff/comparison.h"
#include "meshdiff/metric.h"

namespace meshdiff::engine {

namespace {

//! The scalars of `scalars` that belong to `side`: "side.X" and "X.side", as X.
std::vector<std::pair<std::string, double>> side_scalars(
    const std::vector<std::pair<std::string, double>>& scalars, const std::string& side)
{
    const std::string prefix = side + ".", suffix = "." + side;
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [k, v] : scalars) {
        if (k.rfind(prefix, 0) == 0) {
            out.emplace_back(k.substr(prefix.size()), v);
        } else if (k.size() > suffix.size() &&
                   k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0) {
            out.emplace_back(k.substr(0, k.size() - suffix.size()), v);
        }
    }
    return out;
}

std::string stats_line(const std::string& label, const Stats& s)
{
    // A Stats over no values has no numbers (DESIGN §3): "–", never 0.
    auto number = [&](double v) { return format_value(s.count ? v : NAN, "%.6g"); };
    std::string out = label + ": mean " + number(s.mean) + "  rms " + number(s.rms) + "  max " +
                      number(s.max) + "  p95 " + number(s.p95) + "  (n " + std::to_string(s.count);
    if (s.overflow > 0) {
        out += ", overflow " + std::to_string(s.overflow);
    }
    if (s.nonfinite > 0) {
        out += ", undefined " + std::to_string(s.nonfinite);
    }
    return out + ")\n";
}

std::string scalar_text(double v)
{
    if (!std::isfinite(v)) {
        return "n/a";
    }
    if (v == std::rint(v) && std::fabs(v) < 1e15) {
        return std::to_string(static_cast<long long>(v));
    }
    return format_value(v, "%.6g");
}

void format_metric(const MetricReport& m, const std::string& prefix, std::string& out)
{
    const std::string head = prefix + m.key + ".";
    if (m.declared.summary.empty()) {
        for (const auto& [key, s] : m.stats) {
            out += stats_line(head + key, s);
        }
        for (const auto& [path, v] : m.scalars) {
            out += head + path + ": " + scalar_text(v) + "\n";
        }
        return;
    }
    for (const MetricColumn& c : m.declared.summary) {
        if (const Stats* stats = m.find_stats(c.path)) {
            out += stats_line(head + c.path, *stats);
        } else if (const auto v = m.value(c.path)) {
            out += head + c.path + ": " + scalar_text(*v) + "\n";
        }
    }
}

}  // namespace

std::string format_value(const std::optional<double>& v, const char* format)
{
    if (!v || !std::isfinite(*v)) {
        return "–";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, format, *v);
    return buf;
}

MeshSummary mesh_summary(Registry& reg, const TriangleMesh& mesh, const std::string& path,
                         bool full, const KnownScalars* known, const std::string& side,
                         Progress& progress)
{
    MeshSummary s;
    s.path = path;
    s.vertices = mesh.n_vertices();
    s.faces = mesh.n_faces();
    s.box = bounding_box(mesh);
    s.source_polygons = mesh.source_polygons ? mesh.source_polygons : mesh.n_faces();
    for (const auto& f : mesh.vertex_fields) {
        s.vertex_fields.push_back(f.name);
    }
    s.has_normals = !mesh.normals.empty();
    s.has_colors = !mesh.colors.empty();
    if (!full) {
        return s;
    }
    for (const ComponentInfo* info : reg.components(ComponentKind::Metric)) {
        const Metric& metric = reg.metric(*info);
        const ParamSet params = Registry::params_for(*info, {});
        const MetricContributions declared =
            Registry::invoke(*info, [&] { return metric.contributions(params); });
        if (declared.mesh_summary.empty()) {
            continue;
        }
        std::vector<std::pair<std::string, double>> scalars;
        if (known && known->count(info->id) > 0) {
            scalars = side_scalars(known->at(info->id), side);
        } else {
            const Comparison cmp(mesh, mesh);
            const std::string stage = "summary: " + info->display_name;
            progress.check(0.0, stage);
            scalars = side_scalars(
                Registry::invoke(*info, [&] { return metric.compute(cmp, params, progress); })
                    .scalars,
                "base");
            progress.check(1.0, stage);
        }
        for (const SummaryEntry& e : declared.mesh_summary) {
            for (const auto& [k, v] : scalars) {
                if (k == e.key) {
                    s.measures.push_back({k, v, e.integer});
                }
            }
        }
    }
    // Counts before measures, each in declared order (topology, then area and volume).
    std::stable_partition(s.measures.begin(), s.measures.end(),
                          [](const SummaryValue& v) { return v.integer; });
    return s;
}

std::string format_summary(const MeshSummary& s)
{
    std::string out;
    char buf[256];
    auto line = [&](const std::string& key, const std::string& text) {
        out += key + ": " + text + "\n";
    };
    auto vec = [&](const Vec3& v) {
        std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
        return std::string(buf);
    };
    auto real = [&](double v) {
        if (!std::isfinite(v)) {
            return std::string("null");
        }
        std::snprintf(buf, sizeof buf, "%.9g", v);
        return std::string(buf);
    };
    line("path", s.path);
    line("vertices", std::to_string(s.vertices));
    line("faces", std::to_string(s.faces));
    for (const SummaryValue& m : s.measures) {
        line(m.key, m.integer ? std::to_string(static_cast<long long>(m.value)) : real(m.value));
    }
    line("bbox_min", vec(s.box.min));
    line("bbox_max", vec(s.box.max));
    line("bbox_diagonal", real(s.box.diagonal()));
    line("source_polygons", std::to_string(s.source_polygons));
    std::string names;
    for (const auto& n : s.vertex_fields) {
        names += (names.empty() ? "" : ", ") + n;
    }
    line("vertex_fields", names.empty() ? "none" : names);
    line("has_normals", s.has_normals ? "true" : "false");
    line("has_colors", s.has_colors ? "true" : "false");
    return out;
}

std::string format_report(const Report& r)
{
    std::string out;
    for (const MetricReport& m : r.metrics) {
        format_metric(m, "", out);
    }
    for (const MetricReport& m : r.reverse) {
        format_metric(m, "reverse.", out);
    }
    return out;
}

}  // namespace meshdiff::engine

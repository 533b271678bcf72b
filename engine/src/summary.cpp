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

//! The unit as the console shows it: lengths in mesh units, counts as counts.
std::string unit_text(const std::string& unit, bool integer)
{
    if (unit.empty()) {
        return integer ? "count" : "no unit";
    }
    std::string u = unit;
    for (std::size_t at = u.find("length"); at != std::string::npos; at = u.find("length", at)) {
        u.replace(at, 6, "units");
    }
    return u;
}

//! "0.00411815 (1.63%)": a length also as a percentage of BASE's diagonal (Metro's and
//! MeshLab's habit); other values alone.
std::string value_text(double v, bool length, double diagonal)
{
    if (!std::isfinite(v)) {
        return "–";
    }
    std::string out = v == std::rint(v) && std::fabs(v) < 1e15
                          ? std::to_string(static_cast<long long>(v))
                          : format_value(v, "%.6g");
    if (length) {
        if (const std::string percent = percent_of_diagonal(v, diagonal); !percent.empty()) {
            out += " (" + percent + ")";
        }
    }
    return out;
}

//! One printed row: the label, its value text (a Stats line or one number) and its unit.
struct Row
{
    std::string label, text, unit;
};

const char* const stat_names[] = {"mean", "rms", "max", "p95"};

double stat_of(const Stats& s, int k)
{
    if (s.count == 0) {
        return NAN;  // a Stats over no values has no numbers (DESIGN §3): "–", never 0
    }
    return k == 0 ? s.mean : k == 1 ? s.rms : k == 2 ? s.max : s.p95;
}

std::string counts_text(const Stats& s)
{
    std::string out = "n " + std::to_string(s.count);
    if (s.overflow > 0) {
        out += ", overflow " + std::to_string(s.overflow);
    }
    if (s.nonfinite > 0) {
        out += ", undefined " + std::to_string(s.nonfinite);
    }
    return out;
}

//! The declared lines of one metric (or, for a metric that declares none, every Stats and
//! scalar it reported, without units). Stats rows come whole (`split` false) or one per
//! statistic, for the two-direction table.
std::vector<Row> metric_rows(const MetricReport& m, double diagonal, bool split)
{
    std::vector<MetricColumn> columns = m.declared.summary;
    const bool declared = !columns.empty();
    if (!declared) {
        for (const auto& [key, st] : m.stats) {
            columns.push_back({key, key, "?"});
        }
        for (const auto& [path, v] : m.scalars) {
            columns.push_back({path, path, "?"});
        }
    }
    std::vector<Row> rows;
    const std::string head = m.key + ".";
    for (const MetricColumn& c : columns) {
        const bool length = c.unit == "length";
        if (const Stats* st = m.find_stats(c.path)) {
            const std::string unit = c.unit == "?" ? "unit not declared" : unit_text(c.unit, false);
            if (split) {
                for (int k = 0; k < 4; ++k) {
                    rows.push_back({head + c.path + " " + stat_names[k],
                                    value_text(stat_of(*st, k), length, diagonal), unit});
                }
                continue;
            }
            std::string text;
            for (int k = 0; k < 4; ++k) {
                text += std::string(k ? "  " : "") + stat_names[k] + " " +
                        value_text(stat_of(*st, k), length, diagonal);
            }
            rows.push_back({head + c.path, text + "  (" + counts_text(*st) + ")", unit});
        } else if (const auto v = m.value(c.path); v || m.reports(c.path)) {
            const double x = v ? *v : NAN;
            const bool integer = std::isfinite(x) && x == std::rint(x);
            rows.push_back({head + c.path, value_text(x, length, diagonal),
                            c.unit == "?" ? "unit not declared" : unit_text(c.unit, integer)});
        }
    }
    return rows;
}

void append_warnings(const std::vector<MetricReport>& reports, const std::string& prefix,
                     std::string& out)
{
    for (const MetricReport& m : reports) {
        for (const std::string& w : m.warnings) {
            out += "warning: " + prefix + m.key + ": " + w + "\n";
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

std::string percent_of_diagonal(double length, double diagonal)
{
    if (!(diagonal > 0) || !std::isfinite(diagonal)) {
        return "";
    }
    return format_value(100 * length / diagonal, "%.3g") + "%";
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
    const double diagonal = r.base.box.diagonal();
    std::string out;
    if (std::isfinite(diagonal) && diagonal > 0) {
        out += "BASE's bounding-box diagonal: " + format_value(diagonal, "%.6g") +
               " units (a length's % is of it)\n";
    }
    if (r.reverse.empty()) {
        for (const MetricReport& m : r.metrics) {
            for (const Row& row : metric_rows(m, diagonal, false)) {
                out += row.label + ": " + row.text + "  [" + row.unit + "]\n";
            }
        }
        append_warnings(r.metrics, "", out);
        return out;
    }
    // Both directions: one row per number, BASE -> OTHER beside OTHER -> BASE (the metric run
    // with OTHER as its base, under "reverse" in the report).
    std::vector<Row> forward, backward;
    for (const MetricReport& m : r.metrics) {
        for (Row& row : metric_rows(m, diagonal, true)) {
            forward.push_back(std::move(row));
        }
    }
    for (const MetricReport& m : r.reverse) {
        for (Row& row : metric_rows(m, diagonal, true)) {
            backward.push_back(std::move(row));
        }
    }
    struct Line
    {
        std::string label, a, b, unit;
    };
    std::vector<Line> lines;
    for (const Row& f : forward) {
        lines.push_back({f.label, f.text, "", f.unit});
    }
    for (const Row& b : backward) {
        auto it = std::find_if(lines.begin(), lines.end(),
                               [&](const Line& l) { return l.label == b.label; });
        if (it == lines.end()) {
            lines.push_back({b.label, "", b.text, b.unit});
        } else {
            it->b = b.text;
        }
    }
    std::size_t w0 = 0, w1 = std::string("BASE -> OTHER").size(), w2 = w1;
    for (const Line& l : lines) {
        w0 = std::max(w0, l.label.size());
        w1 = std::max(w1, l.a.size());
        w2 = std::max(w2, l.b.size());
    }
    auto pad = [](const std::string& t, std::size_t w) {
        return t + std::string(w > t.size() ? w - t.size() : 0, ' ');
    };
    std::string table = pad("", w0) + "  " + pad("BASE -> OTHER", w1) + "  " +
                        pad("OTHER -> BASE", w2) + "  unit\n";
    for (const Line& l : lines) {
        table += pad(l.label, w0) + "  " + pad(l.a.empty() ? "–" : l.a, w1) + "  " +
                 pad(l.b.empty() ? "–" : l.b, w2) + "  " + l.unit + "\n";
    }
    out += table;
    append_warnings(r.metrics, "", out);
    append_warnings(r.reverse, "reverse.", out);
    return out;
}

}  // namespace meshdiff::engine

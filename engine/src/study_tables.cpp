// SPDX-License-Identifier: MIT
// The study's outputs as text: results.csv, tables.md (paper Tables 1-3 from what the metrics
// declare) and index.html.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/version.h"
#include "meshdiff/engine/compare.h"
#include "meshdiff/engine/summary.h"
#include "study_outputs.h"

namespace meshdiff::engine {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string fmt_num(double v, const char* format)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

namespace {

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

// A cell of a declared column. A maximum over values of which some overflowed prints as the
// paper prints it: MAX (here "≥ " the run's threshold) and the overflowed fraction, not the
// largest value that was kept.
std::string column_cell(const StudyRow& r, const DeclaredColumn& c)
{
    const std::string& path = c.column.path;
    const MetricReport* m = r.report.metric(c.metric);
    if (m && path.size() > 4 && path.compare(path.size() - 4, 4, ".max") == 0) {
        const Stats* st = m->find_stats(path.substr(0, path.size() - 4));
        if (st && st->overflow > 0) {
            const double total = static_cast<double>(st->count + st->overflow + st->nonfinite);
            char buf[96];
            std::snprintf(buf, sizeof buf, "MAX (≥ %.3g; %.3g%% overflowed)",
                          r.report.settings.overflow_threshold,
                          100.0 * static_cast<double>(st->overflow) / total);
            return buf;
        }
    }
    return format_value(column_value(r, c));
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
        for (const DeclaredColumn& c : columns) row.push_back(column_cell(*r, c));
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
            row.push_back(
                reference
                    ? ""
                    : format_value(m ? m->value(x.key + ".change_pct") : std::nullopt, "%+.3f"));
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
            for (const DeclaredColumn& c : columns) row.push_back(column_cell(r, c));
            t.rows.push_back(std::move(row));
        }
        // Each method's levels together, the methods in the spec's order (the paper's tables
        // keep their authors' order, not the alphabet's).
        std::vector<std::string> order;
        for (const auto& row : t.rows) {
            if (std::find(order.begin(), order.end(), row[0]) == order.end()) {
                order.push_back(row[0]);
            }
        }
        const auto rank = [&](const std::string& m) {
            return std::find(order.begin(), order.end(), m) - order.begin();
        };
        std::stable_sort(t.rows.begin(), t.rows.end(),
                         [&](const auto& a, const auto& b) { return rank(a[0]) < rank(b[0]); });
        out.push_back(std::move(t));
    }
    return out;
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

namespace {

//! One picture of the page: a thumbnail that enlarges on click (the page's script).
std::string picture(const StudyFigure& f, const char* cls)
{
    return "<figure class=\"" + std::string(cls) + "\"><a href=\"" + html_escape(f.path) +
           "\" class=\"zoom\"><img src=\"" + html_escape(f.path) + "\" alt=\"" +
           html_escape(f.caption) + "\" loading=\"eager\"></a><figcaption>" +
           html_escape(f.method.empty() ? f.caption : f.method) + "</figcaption></figure>\n";
}

}  // namespace

void write_index_html(const StudySpec& spec, const std::vector<StudyRow>& rows,
                      const std::vector<StudyFigure>& figures,
                      const std::vector<StudyFigure>& plots, const fs::path& out)
{
    std::string h =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
        html_escape(spec.name) +
        " — meshdiff study</title>\n<style>\n"
        "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;margin:2em;max-width:1400px}\n"
        "table{border-collapse:collapse;margin-bottom:1.5em;font-size:0.9em}\n"
        "th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}\n"
        "th{background:#eee;cursor:pointer}td:first-child{text-align:left}\n"
        "th.asc::after{content:' \\25B2'}th.desc::after{content:' \\25BC'}\n"
        ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(300px,1fr));gap:8px;"
        "align-items:start}\n"
        "figure{margin:0}figure img{width:100%;border:1px solid #ccc;cursor:zoom-in}\n"
        "figure.bar img{width:auto;max-height:320px}\n"
        "figure.plot{display:inline-block;width:48%;margin-right:1%}\n"
        "figcaption{font-size:0.85em}\n.caption{font-size:0.85em;color:#444}\n"
        "#zoom{display:none;position:fixed;inset:0;background:rgba(0,0,0,0.85);z-index:9;"
        "cursor:zoom-out;text-align:center}\n"
        "#zoom img{max-width:96vw;max-height:96vh;margin-top:2vh;background:#fff}\n"
        "</style>\n</head>\n<body>\n<h1>" +
        html_escape(spec.name) + "</h1>\n";
    if (!spec.description.empty())
        h += "<p>" + html_escape(spec.description) + "</p>\n";
    h += "<p>meshdiff " + std::string(version()) + ", seed " + std::to_string(spec.seed) +
         ". Data: <a href=\"results.csv\">results.csv</a>, <a "
         "href=\"tables.md\">tables.md</a>. Click a column to sort a table, a picture to "
         "enlarge it.</p>\n";
    // Each dataset: its groups (tables, then per field a grid of every method's picture with
    // the colour bar, and one histogram of every method on one axis), then its error against
    // faces and time, table and plots together.
    const std::vector<Table> by_faces = error_by_faces_tables(rows);
    std::vector<std::string> datasets;
    for (const auto& r : rows) {
        if (std::find(datasets.begin(), datasets.end(), r.dataset) == datasets.end()) {
            datasets.push_back(r.dataset);
        }
    }
    const auto groups = study_groups(rows);
    for (std::size_t d = 0; d < datasets.size(); ++d) {
        for (const StudyGroup& g : groups) {
            if (g.dataset != datasets[d])
                continue;
            h += "<h2>" + html_escape(g.dataset + " — " + g.level) + "</h2>\n";
            h += quality_table(g).html();
            const Table av = measure_table(g);
            if (!av.rows.empty())
                h += av.html();
            auto of = [&](const std::string& kind, const std::string& field) {
                std::vector<const StudyFigure*> out;
                for (const StudyFigure& f : figures) {
                    if (f.dataset == g.dataset && f.level == g.level && f.kind == kind &&
                        f.field == field) {
                        out.push_back(&f);
                    }
                }
                return out;
            };
            if (const auto meshes = of("mesh", ""); !meshes.empty()) {
                h += "<h3>The meshes</h3>\n<div class=\"grid\">\n";
                for (const auto* f : meshes) h += picture(*f, "panel");
                h += "</div>\n";
            }
            std::vector<std::string> fields;
            for (const StudyFigure& f : figures) {
                if (f.dataset == g.dataset && f.level == g.level && f.kind == "strip") {
                    fields.push_back(f.field);
                }
            }
            for (const std::string& field : fields) {
                const auto strip = of("strip", field);
                h += "<h3>" + html_escape(field) + "</h3>\n<p class=\"caption\">" +
                     html_escape(strip.front()->caption) + " (<a href=\"" +
                     html_escape(strip.front()->path) + "\">the whole strip</a>)</p>\n";
                h += "<div class=\"grid\">\n";
                for (const auto* f : of("panel", field)) h += picture(*f, "panel");
                for (const auto* f : of("bar", field)) h += picture(*f, "bar");
                h += "</div>\n";
                for (const auto* f : of("histogram", field)) h += picture(*f, "plot");
            }
        }
        h += "<h2>" + html_escape(datasets[d]) + ": error against face count and time</h2>\n";
        if (d < by_faces.size())
            h += by_faces[d].html();
        for (const StudyFigure& p : plots) {
            if (p.dataset == datasets[d])
                h += picture(p, "plot");
        }
    }
    // Sortable tables (numbers by value, the rest as text) and the enlarging pictures; marks
    // the page once every picture has loaded, so a headless browser can check it.
    h += "<div id=\"zoom\"><img alt=\"\"></div>\n"
         "<script>\n"
         "document.querySelectorAll('table').forEach(function (t) {\n"
         "  t.querySelectorAll('th').forEach(function (th, col) {\n"
         "    th.addEventListener('click', function () {\n"
         "      var rows = Array.from(t.rows).slice(1), asc = !th.classList.contains('asc');\n"
         "      t.querySelectorAll('th').forEach(function (x) { x.className = ''; });\n"
         "      th.className = asc ? 'asc' : 'desc';\n"
         "      rows.sort(function (a, b) {\n"
         "        var x = a.cells[col].textContent, y = b.cells[col].textContent;\n"
         "        var nx = parseFloat(x), ny = parseFloat(y);\n"
         "        var c = isNaN(nx) || isNaN(ny) ? x.localeCompare(y) : nx - ny;\n"
         "        return asc ? c : -c;\n"
         "      });\n"
         "      rows.forEach(function (r) { t.appendChild(r); });\n"
         "    });\n"
         "  });\n"
         "});\n"
         "var zoom = document.getElementById('zoom');\n"
         "document.querySelectorAll('a.zoom').forEach(function (a) {\n"
         "  a.addEventListener('click', function (e) {\n"
         "    e.preventDefault();\n"
         "    zoom.firstChild.src = a.getAttribute('href');\n"
         "    zoom.style.display = 'block';\n"
         "  });\n"
         "});\n"
         "zoom.addEventListener('click', function () { zoom.style.display = 'none'; });\n"
         "window.addEventListener('load', function () {\n"
         "  var imgs = Array.from(document.images).filter(function (i) {\n"
         "    return i.parentNode !== zoom; }), ok = 0;\n"
         "  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > "
         "0) ++ok;\n"
         "  document.body.setAttribute('data-images-loaded', ok + '/' + imgs.length);\n"
         "});\n</script>\n</body>\n</html>\n";
    write_file_atomic(out, h);
}

}  // namespace meshdiff::engine

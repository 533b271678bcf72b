// SPDX-License-Identifier: MIT
#include "meshdiff/engine/study_images.h"

#include <algorithm>
#include <optional>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cmath>
#include <map>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/figures.h"
#include "meshdiff/render/font.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/image.h"
#include "meshdiff/render/renderer.h"
#include "meshdiff/render/visibility_buffer.h"
#include "meshdiff/stats.h"
#include "meshdiff/engine/compare_images.h"
#include "meshdiff/engine/figure_range.h"
#include "meshdiff/engine/plot.h"

namespace meshdiff::engine {

namespace fs = std::filesystem;

namespace {

//! " [unit]" for a figure of metric `metric_key`: the unit its summary line declares (the
//! fields read back from the cache carry none), as compare's bars show it.
std::string unit_suffix(const Report& report, const std::string& metric_key)
{
    for (const MetricReport& m : report.metrics) {
        if (m.key == metric_key && !m.declared.summary.empty() &&
            !m.declared.summary.front().unit.empty()) {
            return " [" + m.declared.summary.front().unit + "]";
        }
    }
    return "";
}

std::string readable_part(const std::string& name)
{
    std::string out;
    for (const char c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) || c == '_') {
            out += c;
        } else if (c == '%') {
            out += "pct";
        } else if (!out.empty() && out.back() != '-') {
            out += '-';
        }
    }
    while (!out.empty() && out.back() == '-') {
        out.pop_back();
    }
    return out.empty() ? "x" : out;
}

}  // namespace

std::string StemNames::operator()(const std::string& name)
{
    for (const auto& [n, part] : taken_) {
        if (n == name) {
            return part;
        }
    }
    std::string part = readable_part(name);
    const bool clash =
        std::any_of(taken_.begin(), taken_.end(), [&](const auto& t) { return t.second == part; });
    if (clash) {
        // FNV-1a of the name itself: the same name keeps its file name from run to run.
        std::uint32_t h = 2166136261u;
        for (const char c : name) {
            h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
        }
        char hex[16];
        std::snprintf(hex, sizeof hex, "-%06x", h & 0xFFFFFFu);
        part += hex;
    }
    taken_.emplace_back(name, part);
    return part;
}

std::vector<StudyFigure> write_study_images(Registry& reg, const StudySpec& spec,
                                            const std::vector<StudyRow>& rows,
                                            const fs::path& out_dir, StemNames& stems)
{
    std::vector<StudyFigure> figures;
    fs::create_directories(out_dir / "figures");
    render::HeadlessContext context;
    const render::MeshRenderer renderer;
    const ComponentInfo& mapping_info = reg.find(ComponentKind::Mapping, spec.images.mapping);
    const Mapping& mapping = reg.mapping(mapping_info);
    const int w = spec.images.width, h = spec.images.height;
    const render::OffscreenTarget target(w, h);
    const double aspect = static_cast<double>(w) / h;
    const render::Font& font = render::Font::default_font();
    constexpr double label_px = 14;  // label text height of the panels

    for (const StudyGroup& g : study_groups(rows)) {
        const std::string folder = "figures/" + stems(g.dataset) + "/" + stems(g.level) + "/";
        fs::create_directories(out_dir / folder / "meshes");
        // The reference with each method's fields, and the methods' meshes.
        std::vector<TriangleMesh> fields(g.rows.size());
        std::vector<TriangleMesh> meshes(g.rows.size());
        for (std::size_t i = 0; i < g.rows.size(); ++i) {
            fields[i] = load_mesh(reg, g.rows[i]->fields_path.string());
            meshes[i] = load_mesh(reg, g.rows[i]->mesh_path.string());
        }
        // One camera for every picture of the group, fitted to the reference and all results
        // (their vertices, so that the meshes fill the panels).
        std::vector<const TriangleMesh*> all{&fields[0]};
        for (const auto& m : meshes) all.push_back(&m);
        const render::Camera camera =
            render::fit_camera(all, spec.images.azimuth, spec.images.elevation, aspect);

        // Each method's mesh, shaded with its wireframe, so the reader sees what it made.
        std::vector<render::Image> mesh_panels;
        for (std::size_t i = 0; i < g.rows.size(); ++i) {
            const render::GpuMesh gpu(meshes[i], {});
            render::DrawStyle style;
            style.shading = render::Shading::WireframeShaded;
            mesh_panels.push_back(
                labelled(font, render::render_to_image(renderer, target, {&gpu}, camera, style),
                         g.rows[i]->method + ", " + std::to_string(meshes[i].n_faces()) + " faces",
                         label_px));
            const std::string path = folder + "meshes/" + stems(g.rows[i]->method) + ".png";
            mesh_panels.back().write_png(out_dir / path);
            figures.push_back({g.dataset, g.level, "", g.rows[i]->method, path,
                               g.rows[i]->method + ": its mesh, shaded with its edges", "mesh"});
        }

        // The difference images of the paper, as the metrics declare them (distances and the
        // curvature differences: the curvature of the reference alone is the same for every
        // method), in report order, where every method's reference copy has the field.
        std::vector<std::pair<std::string, std::string>> names;  // field, its metric's key
        for (const MetricReport& m : g.rows[0]->report.metrics) {
            for (const std::string& name : m.declared.figures) {
                const bool everywhere =
                    std::all_of(fields.begin(), fields.end(), [&](const TriangleMesh& f) {
                        return std::any_of(f.vertex_fields.begin(), f.vertex_fields.end(),
                                           [&](const NamedField& x) { return x.name == name; });
                    });
                const bool seen = std::any_of(names.begin(), names.end(),
                                              [&](const auto& n) { return n.first == name; });
                if (everywhere && !seen) {
                    names.emplace_back(name, m.key);
                }
            }
        }
        // Every method's field is drawn on the same reference: one copy of it on the GPU, drawn
        // once into a visibility buffer and shaded per method (the methods' copies of the
        // reference hold the same vertices).
        render::GpuMesh reference(fields[0]);
        render::DrawStyle smooth;
        smooth.shading = render::Shading::Smooth;
        std::optional<render::VisibilityBuffer> visible;
        if (render::VisibilityBuffer::affordable(w, h)) {
            visible.emplace(renderer, fields[0], reference, camera, smooth, w, h);
        }
        auto on_reference = [&](std::size_t i, const std::vector<Rgba>& colors) {
            if (fields[i].n_vertices() != fields[0].n_vertices()) {  // not the same copy after all
                const render::GpuMesh own(fields[i], colors);
                return render::render_to_image(renderer, target, {&own}, camera, smooth);
            }
            if (visible && render::VisibilityBuffer::can_shade(smooth, colors)) {
                return visible->shade(colors);
            }
            reference.set_colors(colors);
            return render::render_to_image(renderer, target, {&reference}, camera, smooth);
        };
        for (const auto& [name, metric_key] : names) {
            // One range for every method of the group: the pictures compare (USERS.md 5). The
            // rule: the field's own, its metric's, else the study's (default clip:99, so that
            // one sliver's curvature no longer paints every method blue).
            const auto own = spec.images.ranges.find(name);
            const auto metric_rule = spec.images.ranges.find(metric_key);
            const RangeRule rule =
                parse_range_rule(own != spec.images.ranges.end()           ? own->second
                                 : metric_rule != spec.images.ranges.end() ? metric_rule->second
                                                                           : spec.images.range);
            std::vector<const std::vector<double>*> values;
            for (const auto& m : fields) {
                const auto it = std::find_if(m.vertex_fields.begin(), m.vertex_fields.end(),
                                             [&](const NamedField& x) { return x.name == name; });
                values.push_back(&it->values);
            }
            const FigureRange fr = pooled_range(values, rule, spec.overflow_threshold);
            if (fr.empty)
                continue;  // no finite value anywhere: nothing to colour
            const bool is_signed = fr.is_signed;
            const double lo = fr.range.lo, hi = fr.range.hi;
            const std::size_t overflow = fr.left_out;
            ParamOverrides overrides = {{mapping_info.id + ".range", fixed_range_text(fr.range)}};
            const ParamSet params = Registry::params_for(mapping_info, overrides);

            std::vector<render::Image> panels;
            MappingOutput last;
            const std::string field_part = stems(name);
            fs::create_directories(out_dir / folder / field_part);
            // Every method's distribution on one x-axis: the shared range in 48 bins (values
            // beyond it in the end bins, as their colours), in % of each method's vertices.
            Plot hist;
            hist.title = name + ": every method on one axis";
            hist.x_label = name + unit_suffix(g.rows[0]->report, metric_key);
            hist.y_label = "% of the vertices";
            hist.width = 640;
            hist.height = 400;
            for (std::size_t i = 0; i < g.rows.size(); ++i) {
                ScalarField field;
                field.name = name;
                field.kind = is_signed ? FieldKind::Signed : FieldKind::Magnitude;
                field.values = *values[i];
                const MappingInput input{fields[i], field};
                last = Registry::invoke(mapping_info, [&] { return mapping.map(input, params); });
                panels.push_back(
                    labelled(font, on_reference(i, last.colors),
                             g.rows[i]->method + ", " + std::to_string(g.rows[i]->faces) + " faces",
                             label_px));
                const std::string panel_path =
                    folder + field_part + "/" + stems(g.rows[i]->method) + ".png";
                panels.back().write_png(out_dir / panel_path);
                figures.push_back({g.dataset, g.level, name, g.rows[i]->method, panel_path,
                                   name + " of " + g.rows[i]->method + " on the reference",
                                   "panel"});
                constexpr int bins = 48;
                std::vector<double> counts(bins, 0);
                double n = 0;
                for (const double v : field.values) {
                    if (!std::isfinite(v) || std::abs(v) > spec.overflow_threshold) {
                        continue;
                    }
                    const double t = (v - lo) / (hi - lo);
                    counts[std::clamp(static_cast<int>(t * bins), 0, bins - 1)] += 1;
                    n += 1;
                }
                PlotSeries series{g.rows[i]->method, {}};
                for (int b = 0; b < bins && n > 0; ++b) {
                    series.points.emplace_back(lo + (b + 0.5) * (hi - lo) / bins,
                                               100 * counts[b] / n);
                }
                hist.series.push_back(std::move(series));
            }
            render::ColorBar bar{name + unit_suffix(g.rows[0]->report, metric_key),
                                 last.range,
                                 last.ramp,
                                 last.legend,
                                 {}};
            mark_clipped(bar, fr);
            if (overflow > 0) {
                bar.notes.push_back(std::to_string(overflow) +
                                    " overflowed or undefined values left out of the range");
            }
            const render::Image bar_image = render::draw_color_bar(font, bar, h);
            panels.push_back(bar_image);
            char caption_head[256];
            std::snprintf(caption_head, sizeof caption_head,
                          "%s on the reference, every method on one range [%s, %s]: ", name.c_str(),
                          render::format_number(lo).c_str(), render::format_number(hi).c_str());
            const std::string caption = caption_head + describe_range(fr);
            const std::string strip = folder + field_part + ".png";
            compose(font, panels, g.dataset + ", " + g.level + ": " + name, {caption}, label_px)
                .write_png(out_dir / strip);
            const std::string bar_stem = folder + field_part + "_bar";
            bar_image.write_png(out_dir / (bar_stem + ".png"));
            write_file_atomic(out_dir / (bar_stem + ".svg"), render::color_bar_svg(font, bar, h));
            figures.push_back(
                {g.dataset, g.level, name, "", bar_stem + ".png", "colour bar of " + name, "bar"});
            const std::string hist_stem = folder + field_part + "_histogram";
            write_file_atomic(out_dir / (hist_stem + ".svg"), plot_svg(hist));
            write_plot_png(hist, out_dir / (hist_stem + ".png"));
            figures.push_back({g.dataset, g.level, name, "", hist_stem + ".png",
                               name + ": the distribution of every method on one axis",
                               "histogram"});
            figures.push_back({g.dataset, g.level, name, "", strip, caption, "strip"});
        }
    }
    return figures;
}

}  // namespace meshdiff::engine

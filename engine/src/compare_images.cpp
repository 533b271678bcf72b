// SPDX-License-Identifier: MIT
#include "meshdiff/engine/compare_images.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>

#include <tbb/task_group.h>

#include "meshdiff/errors.h"
#include "meshdiff/log.h"
#include "meshdiff/metric.h"
#include "meshdiff/comparison.h"
#include "meshdiff/output_files.h"
#include "meshdiff/geometry.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/font.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/render/visibility_buffer.h"
#include "meshdiff/spatial.h"
#include "meshdiff/engine/figure_range.h"

namespace meshdiff::engine {

namespace fs = std::filesystem;
using namespace meshdiff::render;

const ComponentInfo& choose_mapping(const Registry& reg, const std::string& requested,
                                    FieldKind kind)
{
    if (!requested.empty()) {
        return reg.find(ComponentKind::Mapping, requested);
    }
    return reg.find(ComponentKind::Mapping, kind == FieldKind::Signed ? "coolwarm" : "rainbow");
}

MappingOutput apply_mapping(Registry& reg, const ComponentInfo& info,
                            const ParamOverrides& overrides, const MappingInput& input)
{
    const ParamSet params = Registry::params_for(info, overrides);
    MappingOutput out =
        Registry::invoke(info, [&] { return reg.mapping(info).map(input, params); });
    if (!out.colors.empty() && out.colors.size() != input.mesh.n_vertices()) {
        throw Error(info.id + ": " + std::to_string(out.colors.size()) + " colours for " +
                    std::to_string(input.mesh.n_vertices()) + " vertices");
    }
    if (!out.geometry.faces.empty() && !out.geometry.colors.empty() &&
        out.geometry.colors.size() != out.geometry.n_vertices()) {
        throw Error(info.id + ": extra geometry has " + std::to_string(out.geometry.colors.size()) +
                    " colours for " + std::to_string(out.geometry.n_vertices()) + " vertices");
    }
    return out;
}

namespace {

bool legend_mentions(const MappingOutput& m, const std::string& word)
{
    return std::any_of(m.legend.begin(), m.legend.end(), [&](const LegendEntry& e) {
        return e.label.find(word) != std::string::npos;
    });
}

std::string vertices(std::size_t n)
{
    return std::to_string(n) + (n == 1 ? " vertex" : " vertices");
}

}  // namespace

ColorBar field_color_bar(const ScalarField& field, const MappingOutput& mapped, const Stats& stats)
{
    ColorBar bar;
    bar.title = field.name + (field.unit.empty() ? "" : " [" + field.unit + "]");
    bar.range = mapped.range;
    bar.ramp = mapped.ramp;
    bar.legend = mapped.legend;
    // The paper's Table 1 lesson: a curvature that overflowed must be seen to have, so the count
    // is always printed, even when the mapping does not list it.
    if (stats.overflow > 0 && !legend_mentions(mapped, "overflow")) {
        bar.notes.push_back("overflow (|v| > 3.4e10): " + vertices(stats.overflow));
    }
    if (stats.nonfinite > 0 && !legend_mentions(mapped, "undefined")) {
        bar.notes.push_back("undefined: " + vertices(stats.nonfinite));
    }
    return bar;
}

std::string file_stem(const std::string& name)
{
    std::string s;
    bool changed = name.empty();
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-';
        s += ok ? c : '_';
        changed = changed || !ok;
    }
    if (!changed) {
        return s;
    }
    // A name that had to be changed gets a short hash of the original, so that `a/b` and `a_b`
    // (or `q/1` and `q_1`) do not share a figure file; a safe name stays as it is, so file
    // names only change where they were ambiguous before.
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (unsigned char c : name) {
        h = (h ^ c) * 16777619u;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "-%06x", h & 0xffffffu);
    return (s.empty() ? "field" : s) + hex;
}

namespace {

constexpr Rgba8 ink{30, 30, 30, 255};
constexpr Rgba8 grey_ink{90, 90, 90, 255};

std::string display_name(const std::string& path_or_uri)
{
    if (is_uri(path_or_uri)) {
        return path_or_uri;
    }
    return fs::path(path_or_uri).filename().string();
}

std::string faces_label(const std::string& role, const std::string& name, const TriangleMesh& m)
{
    return role + ": " + name + " (" + std::to_string(m.n_faces()) + " faces)";
}

}  // namespace

Image labelled(const Font& font, const Image& picture, const std::string& label, double px)
{
    const int band = static_cast<int>(px * 1.9);
    Image out(picture.width(), picture.height() + band, {255, 255, 255, 255});
    font.draw(out, label, picture.width() / 2.0, band - px * 0.55, px, ink, Align::Centre);
    out.blit(picture, 0, band);
    return out;
}

Image compose(const Font& font, const std::vector<Image>& panels, const std::string& title,
              const std::vector<std::string>& captions, double px)
{
    const int gap = static_cast<int>(px);
    int w = gap, h = 0;
    for (const auto& p : panels) {
        w += p.width() + gap;
        h = std::max(h, p.height());
    }
    const int title_band = static_cast<int>(px * 2.6);
    const int caption_band = static_cast<int>(px * 1.5 * double(captions.size()) + px * 0.8);
    Image out(w, title_band + h + caption_band, {255, 255, 255, 255});
    font.draw(out, title, gap, px * 1.9, px * 1.2, ink);
    int x = gap;
    for (const auto& p : panels) {
        out.blit(p, x, title_band);
        x += p.width() + gap;
    }
    double y = title_band + h + px * 1.3;
    for (const auto& c : captions) {
        font.draw(out, c, gap, y, px * 0.9, grey_ink);
        y += px * 1.5;
    }
    return out;
}

namespace {

std::string range_caption(const ScalarField& f, const Stats& s, const MapRange& r)
{
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s on BASE: colours span [%s, %s]; data min %s, max %s, mean %s, rms %s "
                  "(n %zu)",
                  f.name.c_str(), format_number(r.lo).c_str(), format_number(r.hi).c_str(),
                  format_number(s.min).c_str(), format_number(s.max).c_str(),
                  format_number(s.mean).c_str(), format_number(s.rms).c_str(), s.count);
    std::string out = buf;
    if (s.overflow > 0) {
        out += "; overflow " + std::to_string(s.overflow);
    }
    if (s.nonfinite > 0) {
        out += "; undefined " + std::to_string(s.nonfinite);
    }
    return out;
}

void write_text(const fs::path& p, const std::string& bytes, std::vector<fs::path>& written)
{
    write_file_atomic(p, bytes);
    written.push_back(p);
}

//! PNGs encoded and written on worker threads while the GL thread renders the next picture
//! (encoding was a fifth of `--images`); every write joins the caller's OutputBatch.
class PngQueue
{
public:
    ~PngQueue()
    {
        try {
            tasks_.wait();
        } catch (...) {  // already reported by wait() on the normal path
        }
    }
    void write(const fs::path& p, Image img, std::vector<fs::path>& written)
    {
        written.push_back(p);
        tasks_.run([this, p, img = std::move(img)] {
            const OutputBatch::Join join(batch_);
            img.write_png(p);
        });
    }
    void wait() { tasks_.wait(); }

private:
    OutputBatch* batch_ = OutputBatch::current();
    tbb::task_group tasks_;
};

//! Which fields to draw: `wanted` by name, "all", or (empty) the metrics' declared figures.
std::vector<const ScalarField*> fields_to_draw(const CompareOutput& r,
                                               const std::vector<std::string>& wanted)
{
    std::vector<const ScalarField*> out;
    bool all = std::find(wanted.begin(), wanted.end(), "all") != wanted.end();
    std::vector<std::string> names = wanted;
    if (wanted.empty()) {
        for (const MetricReport& m : r.report.metrics) {
            names.insert(names.end(), m.declared.figures.begin(), m.declared.figures.end());
        }
        // Metrics that declare no figures (a plugin of its own, a hand-made result): all.
        all = names.empty();
    }
    for (const std::string& n : names) {
        if (all || n == "all") {
            continue;
        }
        const bool known = std::any_of(r.vertex_fields.begin(), r.vertex_fields.end(),
                                       [&](const ScalarField& f) { return f.name == n; });
        if (!known && !wanted.empty()) {
            std::string have;
            for (const ScalarField& f : r.vertex_fields) {
                have += (have.empty() ? "" : ", ") + f.name;
            }
            throw ParamError("--image-fields: no per-vertex field '" + n + "' (has: " + have + ")");
        }
    }
    for (const ScalarField& f : r.vertex_fields) {
        if (all || std::find(names.begin(), names.end(), f.name) != names.end()) {
            out.push_back(&f);
        }
    }
    return out;
}

}  // namespace

MappingOutput flag_colors(const ScalarField& f)
{
    const Rgba palette[] = {{0.00f, 0.45f, 0.70f, 1}, {0.84f, 0.37f, 0.00f, 1},
                            {0.80f, 0.47f, 0.65f, 1}, {0.10f, 0.10f, 0.10f, 1},
                            {0.90f, 0.62f, 0.00f, 1}, {0.00f, 0.62f, 0.45f, 1},
                            {0.94f, 0.89f, 0.26f, 1}, {0.34f, 0.71f, 0.91f, 1}};
    const Rgba none{0.85f, 0.85f, 0.85f, 1};
    const std::size_t n = std::min<std::size_t>(f.categories.size(), 8);
    // Which flag colours a vertex with several: the rarest first, so a few non-manifold
    // vertices on a long boundary still show.
    std::vector<std::size_t> count(n, 0);
    std::size_t unflagged = 0;
    for (const double v : f.values) {
        const auto bits = std::isfinite(v) && v >= 0 ? static_cast<std::uint64_t>(v) : 0;
        unflagged += bits == 0 ? 1 : 0;
        for (std::size_t i = 0; i < n; ++i) {
            count[i] += (bits >> i) & 1u;
        }
    }
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i) {
        if (count[i] > 0 && !f.categories[i].empty()) {
            order.push_back(i);
        }
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return count[a] < count[b]; });
    MappingOutput out;
    out.colors.assign(f.values.size(), none);
    for (std::size_t k = 0; k < f.values.size(); ++k) {
        const double v = f.values[k];
        const auto bits = std::isfinite(v) && v >= 0 ? static_cast<std::uint64_t>(v) : 0;
        for (const std::size_t i : order) {
            if ((bits >> i) & 1u) {
                out.colors[k] = palette[i];
                break;
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!f.categories[i].empty()) {
            out.legend.push_back({palette[i], f.categories[i] + ": " + vertices(count[i])});
        }
    }
    out.legend.push_back({none, "no flag: " + vertices(unflagged)});
    return out;
}

std::vector<double> own_field_of_other(Registry& reg, const CompareOutput& r,
                                       const std::string& field, std::string& key)
{
    const std::string suffix = "_difference";
    if (field.size() <= suffix.size() ||
        field.compare(field.size() - suffix.size(), suffix.size(), suffix) != 0 ||
        r.other.n_faces() == 0) {
        return {};
    }
    key = field.substr(0, field.size() - suffix.size());
    const std::string base_name = key + "_base";
    const bool has_base = std::any_of(r.vertex_fields.begin(), r.vertex_fields.end(),
                                      [&](const ScalarField& f) { return f.name == base_name; });
    const ComponentInfo* info = reg.try_find(ComponentKind::Metric, key);
    if (!has_base || !info) {
        return {};
    }
    ParamOverrides overrides;
    for (const auto& [k, v] : r.report.settings.params) {
        if (k.rfind(info->id + ".", 0) == 0) {
            overrides[k] = format_param(v);
        }
    }
    const Comparison cmp(r.other, r.other);
    MetricResult own = Registry::invoke(*info, [&] {
        return reg.metric(*info).compute(cmp, Registry::params_for(*info, overrides),
                                         Progress::none());
    });
    for (MetricField& f : own.fields) {
        if (f.field.name == base_name && f.field.values.size() == r.other.n_vertices()) {
            return std::move(f.field.values);
        }
    }
    return {};
}

std::vector<fs::path> write_images(Registry& reg, const CompareOutput& r, const ImageSettings& s,
                                   Progress& progress, PreparedRenderer* prepared)
{
    const std::vector<const ScalarField*> drawn = fields_to_draw(r, s.fields);
    // One step per field and one for the shared pictures (side by side, overlay, animation).
    const double steps = static_cast<double>(drawn.size() + 1);
    progress.check(0.0, "figures");
    const Font& font = Font::default_font();
    if (s.panel_width < 16 || s.panel_height < 16) {
        throw ParamError("--size: a picture needs at least 16x16 pixels");
    }
    fs::create_directories(s.dir);
    std::vector<fs::path> written;
    const double scale = std::clamp(s.panel_height / 480.0, 0.75, 3.0);
    const double px = 16 * scale;

    using Clock = std::chrono::steady_clock;
    const auto t_start = Clock::now();
    std::optional<HeadlessContext> own_context;
    std::optional<MeshRenderer> own_renderer;
    if (!prepared) {
        own_context.emplace();
        own_renderer.emplace();
    }
    const MeshRenderer& renderer = prepared ? prepared->take() : *own_renderer;
    GpuMesh base(*r.base);
    const GpuMesh other(r.other);
    const double aspect = double(s.panel_width) / s.panel_height;
    // One camera for both meshes, fitted to their vertices: the pictures line up, and the
    // meshes fill the panels.
    const Camera camera = fit_camera({r.base.get(), &r.other}, s.azimuth, s.elevation, aspect);
    DrawStyle style;
    style.shading = s.shading;
    style.wire_width = static_cast<float>(std::max(1.0, scale));
    const OffscreenTarget target(s.panel_width, s.panel_height);
    const auto t_context = Clock::now();
    int views = 0;
    double view_seconds = 0;
    // Every GL draw counted and timed, for the debug line at the end.
    auto timed = [&](auto&& draw) {
        const auto t0 = Clock::now();
        auto result = draw();
        ++views;
        view_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        return result;
    };
    auto view = [&](const std::vector<const GpuMesh*>& meshes, const Camera& cam) {
        return timed([&] { return render_to_image(renderer, target, meshes, cam, style); });
    };
    // BASE is shown in up to nine colourings on one camera: drawn once into a visibility buffer,
    // each colouring is then a pass over the pixels instead of a draw (where the style allows).
    std::optional<VisibilityBuffer> base_visible;
    if (VisibilityBuffer::can_shade(style, {}) &&
        VisibilityBuffer::affordable(s.panel_width, s.panel_height)) {
        timed([&] {
            return &base_visible.emplace(renderer, *r.base, base, camera, style, s.panel_width,
                                         s.panel_height);
        });
    }
    // BASE in per-vertex colours, unmoved and alone (empty: the neutral grey).
    auto base_view = [&](const std::vector<Rgba>& colors) {
        if (base_visible && VisibilityBuffer::can_shade(style, colors)) {
            return base_visible->shade(colors);
        }
        base.set_colors(colors);
        Image img = view({&base}, camera);
        base.set_colors({});
        return img;
    };
    const std::string base_name = display_name(s.base_name);
    const std::string other_name = display_name(s.other_name);
    const Image base_plain =
        labelled(font, base_view({}), faces_label("BASE", base_name, *r.base), px);
    const Image other_plain =
        labelled(font, view({&other}, camera), faces_label("OTHER", other_name, r.other), px);

    const std::vector<double> weights = vertex_areas(*r.base);
    double done = 0;
    PngQueue pngs;
    auto write_png = [&pngs](const fs::path& p, Image img, std::vector<fs::path>& w) {
        pngs.write(p, std::move(img), w);
    };
    for (const ScalarField* drawn_field : drawn) {
        const ScalarField& field = *drawn_field;
        progress.check(done++ / steps, "figures");
        const std::string stem = file_stem(field.name);
        if (field.kind == FieldKind::Flags) {
            // Categories, not a scale: one colour per flag and a legend, no colour bar and no
            // histogram of bit values.
            const MappingOutput flags = flag_colors(field);
            const Image field_view =
                labelled(font, base_view(flags.colors), field.name + " on BASE (by flag)", px);
            ColorBar legend;
            legend.title = field.name;
            legend.legend = flags.legend;
            const Image legend_img = draw_color_bar(font, legend, field_view.height(), scale);
            write_png(s.dir / (stem + "_triptych.png"),
                      compose(font, {other_plain, base_plain, field_view, legend_img},
                              field.name + (field.label.empty() ? "" : ": " + field.label) +
                                  "  —  OTHER " + other_name + "  vs  BASE " + base_name,
                              {"each vertex in the colour of its rarest flag; counts in the "
                               "legend"},
                              px),
                      written);
            write_png(s.dir / (stem + "_colorbar.png"), draw_color_bar(font, legend, 480, 1.0),
                      written);
            write_text(s.dir / (stem + "_colorbar.svg"), color_bar_svg(font, legend, 480), written);
            continue;
        }
        const Stats stats =
            summarize(field.values, weights, r.report.settings.overflow_threshold, s.bins);
        const ComponentInfo& info = choose_mapping(reg, s.mapping, field.kind);
        // The colours' range: clip:99 unless the user gave the mapping a range of its own
        // (`--set rainbow.range=data` is the paper's dynamic scaling), so that one sliver's
        // curvature of 1e10 no longer paints the whole triptych in the bottom colour.
        ParamOverrides overrides = s.overrides;
        const FigureRange clip =
            pooled_range({&field.values}, RangeRule{}, r.report.settings.overflow_threshold);
        const std::optional<FigureRange> fr =
            use_figure_range(info, clip, overrides) ? std::optional(clip) : std::nullopt;
        const MappingOutput mapped = apply_mapping(
            reg, info, overrides, {.mesh = *r.base, .field = field, .other = &r.other});
        ColorBar bar = field_color_bar(field, mapped, stats);
        if (fr) {
            mark_clipped(bar, *fr);
        }

        Image field_picture;
        if (mapped.geometry.faces.empty() && mapped.mesh_offset == Vec3{0, 0, 0}) {
            field_picture = base_view(mapped.colors);
        } else {
            base.set_colors(mapped.colors);
            base.set_offset(mapped.mesh_offset);
            std::vector<const GpuMesh*> meshes = {&base};
            std::optional<GpuMesh> extra;
            if (!mapped.geometry.faces.empty()) {
                extra.emplace(mapped.geometry, mapped.geometry.colors);
                meshes.push_back(&*extra);
            }
            field_picture = view(meshes, camera);
            base.set_colors({});
            base.set_offset({0, 0, 0});
        }
        const Image field_view =
            labelled(font, field_picture, field.name + " on BASE (" + info.id + ")", px);
        Image bar_img = draw_color_bar(font, bar, field_view.height(), scale);

        const std::string title = field.name + (field.label.empty() ? "" : ": " + field.label) +
                                  "  —  OTHER " + other_name + "  vs  BASE " + base_name;
        std::vector<std::string> captions = {range_caption(field, stats, mapped.range)};
        captions.push_back(fr ? "range: " + describe_range(*fr)
                              : "range: as the mapping's own `range` parameter sets it");
        // A curvature difference: OTHER and BASE in their own curvature, on one range with one
        // bar (the paper's Figures 8-10), then the difference on its own bar.
        std::vector<Image> panels = {other_plain, base_plain};
        std::string key;
        std::vector<double> other_own = own_field_of_other(reg, r, field.name, key);
        const auto base_own =
            std::find_if(r.vertex_fields.begin(), r.vertex_fields.end(),
                         [&](const ScalarField& f) { return f.name == key + "_base"; });
        if (!other_own.empty() && base_own != r.vertex_fields.end()) {
            // The two meshes' own values pooled: the sign picks the mapping (coolwarm for a
            // signed curvature), and clip:99 of the pool is its range unless the user set one.
            const FigureRange pooled = pooled_range({&base_own->values, &other_own}, RangeRule{},
                                                    r.report.settings.overflow_threshold);
            const ComponentInfo& own_info = choose_mapping(
                reg, s.mapping, pooled.is_signed ? FieldKind::Signed : FieldKind::Magnitude);
            ParamOverrides own_overrides = s.overrides;
            const bool own_range = use_figure_range(own_info, pooled, own_overrides);
            if (!pooled.empty) {
                // BASE's own field as it is, but for the kind the pool gives; OTHER's the same
                // with its values (metadata copied, not BASE's values).
                const FieldKind kind = pooled.is_signed ? FieldKind::Signed : FieldKind::Magnitude;
                ScalarField other_field{.name = base_own->name,
                                        .label = base_own->label,
                                        .location = base_own->location,
                                        .side = base_own->side,
                                        .kind = kind,
                                        .unit = base_own->unit,
                                        .values = std::move(other_own)};
                ScalarField base_field = *base_own;
                base_field.kind = kind;
                const MappingOutput other_mapped = apply_mapping(
                    reg, own_info, own_overrides, {.mesh = r.other, .field = other_field});
                const MappingOutput base_mapped = apply_mapping(
                    reg, own_info, own_overrides, {.mesh = *r.base, .field = base_field});
                const GpuMesh other_coloured(r.other, other_mapped.colors);
                panels = {labelled(font, view({&other_coloured}, camera),
                                   faces_label("OTHER", other_name, r.other) + ", own " + key, px),
                          labelled(font, base_view(base_mapped.colors),
                                   faces_label("BASE", base_name, *r.base) + ", own " + key, px)};
                ColorBar own_bar;
                own_bar.title = key + (base_own->unit.empty() ? "" : " [" + base_own->unit + "]");
                own_bar.range = base_mapped.range;
                own_bar.ramp = base_mapped.ramp;
                if (own_range) {
                    mark_clipped(own_bar, pooled);
                }
                panels.push_back(draw_color_bar(font, own_bar, field_view.height(), scale));
                captions.push_back("left and middle: each mesh's own " + key + ", one range: " +
                                   (own_range ? describe_range(pooled)
                                              : "as the mapping's own `range` parameter sets it"));
            }
        }
        panels.push_back(field_view);
        panels.push_back(bar_img);
        write_png(s.dir / (stem + "_triptych.png"), compose(font, panels, title, captions, px),
                  written);
        write_png(s.dir / (stem + "_colorbar.png"), draw_color_bar(font, bar, 480, 1.0), written);
        write_text(s.dir / (stem + "_colorbar.svg"), color_bar_svg(font, bar, 480), written);
        char hist_title[160];
        std::snprintf(hist_title, sizeof hist_title, "%s: %zu values in %zu bins",
                      field.name.c_str(), stats.count, stats.histogram.counts.size());
        write_png(s.dir / (stem + "_histogram.png"),
                  draw_histogram(font, stats.histogram, bar, hist_title, 800, 450, 1.0), written);
        write_text(s.dir / (stem + "_histogram.csv"), histogram_csv(stats.histogram), written);
    }

    write_png(
        s.dir / "side_by_side.png",
        compose(font, {other_plain, base_plain}, "OTHER | BASE, one camera (the paper's order)",
                {"view azimuth " + format_number(s.azimuth) + "°, elevation " +
                 format_number(s.elevation) + "°"},
                px),
        written);

    if (const ComponentInfo* info = reg.try_find(ComponentKind::Mapping, "overlay");
        info && !r.vertex_fields.empty()) {
        const MappingOutput mapped =
            apply_mapping(reg, *info, s.overrides,
                          {.mesh = *r.base, .field = r.vertex_fields.front(), .other = &r.other});
        base.set_colors(mapped.colors);
        base.set_offset(mapped.mesh_offset);
        std::vector<const GpuMesh*> meshes = {&base};
        std::optional<GpuMesh> extra;
        Aabb box = base.bounds();
        if (!mapped.geometry.faces.empty()) {
            extra.emplace(mapped.geometry, mapped.geometry.colors);
            meshes.push_back(&*extra);
            box = box_union(box, extra->bounds());
        }
        const Camera overlay_camera = fit_camera(box, s.azimuth, s.elevation, aspect);
        ColorBar legend;
        legend.title = "overlay";
        legend.legend = mapped.legend;
        const Image picture = view(meshes, overlay_camera);
        const Image legend_img = draw_color_bar(font, legend, picture.height(), scale);
        write_png(s.dir / "overlay.png",
                  compose(font, {picture, legend_img},
                          "Overlay: BASE " + base_name + " and OTHER " + other_name,
                          {"each mesh's centre (mean of its vertex positions) moved to the "
                           "origin (" +
                           info->id + ")"},
                          px),
                  written);
        base.set_colors({});
        base.set_offset({0, 0, 0});
    }
    // The paper's ranked animation as a strip of frames: at time t the vertices whose rank puts
    // them in the first t of the order (mapping.animation, reveal mode) show their colour, the
    // rest stay neutral grey.
    if (const ComponentInfo* info = reg.try_find(ComponentKind::Mapping, "animation");
        info && s.animation && !drawn.empty()) {
        const ScalarField& field = *drawn.front();
        const MappingOutput mapped =
            apply_mapping(reg, *info, s.overrides, {.mesh = *r.base, .field = field});
        if (mapped.reveal.size() == r.base->n_vertices() &&
            mapped.colors.size() == r.base->n_vertices()) {
            // The vertices revealed by time t in their colour, the rest neutral grey.
            auto revealed = [&](float t) {
                std::vector<Rgba> colors(r.base->n_vertices(), neutral_grey);
                for (std::size_t i = 0; i < colors.size(); ++i) {
                    if (mapped.reveal[i] <= t) {
                        colors[i] = mapped.colors[i];
                    }
                }
                return colors;
            };
            constexpr int frames = 5;
            std::vector<Image> strip;
            for (int k = 1; k <= frames; ++k) {
                const float t = float(k) / frames;
                strip.push_back(labelled(font, base_view(revealed(t)),
                                         "t = " + format_number(t) + ": first " +
                                             std::to_string(k * 100 / frames) + " % by rank",
                                         px));
            }
            const ColorBar bar = field_color_bar(
                field, mapped,
                summarize(field.values, weights, r.report.settings.overflow_threshold, s.bins));
            strip.push_back(draw_color_bar(font, bar, strip.front().height(), scale));
            write_png(
                s.dir / (file_stem(field.name) + "_animation.png"),
                compose(font, strip, "Ranked animation of " + field.name + " on BASE " + base_name,
                        {"vertices appear in the order of their values (" + info->id +
                         ", order and mode: --set animation.KEY=VALUE)"},
                        px),
                written);
            // The animation itself as numbered frames (animation/FIELD_reveal_0001.png ...):
            // the reveal in rank order, then BASE moving onto OTHER along the comparison pairs
            // (mapping.animation in blend mode), coloured by the field throughout.
            const fs::path frames_dir = s.dir / "animation";
            fs::create_directories(frames_dir);
            constexpr int movie_frames = 12;
            auto frame_name = [&](const char* mode, int k) {
                char buf[16];
                std::snprintf(buf, sizeof buf, "_%04d.png", k);
                return frames_dir / (file_stem(field.name) + "_" + mode + buf);
            };
            for (int k = 0; k < movie_frames; ++k) {
                const float t = float(k + 1) / movie_frames;
                write_png(frame_name("reveal", k + 1), base_view(revealed(t)), written);
            }
            if (r.other.n_faces() > 0) {
                const TriangleBvh other_index(r.other);
                const ClosestPoints pairs = other_index.closest_all(r.base->positions, 0);
                ParamOverrides blend = s.overrides;
                blend[info->id + ".mode"] = "blend";
                const MappingOutput moved = apply_mapping(
                    reg, *info, blend,
                    {.mesh = *r.base, .field = field, .other = &r.other, .pairs = pairs});
                for (int k = 0;
                     k < movie_frames && moved.blend_target.size() == r.base->n_vertices(); ++k) {
                    const double t = double(k) / (movie_frames - 1);
                    TriangleMesh m;
                    m.faces = r.base->faces;
                    m.positions.resize(r.base->n_vertices());
                    for (std::size_t i = 0; i < m.positions.size(); ++i) {
                        m.positions[i] = (1 - t) * r.base->positions[i] + t * moved.blend_target[i];
                    }
                    const GpuMesh g(m, moved.colors);
                    write_png(frame_name("blend", k + 1), view({&g}, camera), written);
                }
            }
        }
    }
    const auto t_drawn = Clock::now();
    pngs.wait();
    if (log_enabled(LogLevel::Debug)) {
        const auto seconds = [](Clock::time_point a, Clock::time_point b) {
            return format_number(std::chrono::duration<double>(b - a).count());
        };
        log_message(LogLevel::Debug,
                    "figures: GL context and meshes " + seconds(t_start, t_context) + " s, " +
                        std::to_string(views) + " views " + format_number(view_seconds) +
                        " s, the rest drawn by " + seconds(t_context, t_drawn) + " s, PNGs done " +
                        seconds(t_drawn, Clock::now()) + " s later");
    }
    progress.check(1.0, "figures");
    return written;
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
#include "meshdiff/engine/render_picture.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/render/camera.h"
#include "meshdiff/render/figures.h"
#include "meshdiff/render/font.h"
#include "meshdiff/render/headless_context.h"
#include "meshdiff/engine/compare_images.h"

namespace meshdiff::engine {

using namespace meshdiff::render;

namespace {

std::optional<double> to_double(std::string_view s)
{
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::string field_names(const TriangleMesh& m)
{
    std::string names;
    for (const auto& f : m.vertex_fields) {
        names += (names.empty() ? "" : ", ") + f.name;
    }
    return names.empty() ? "none" : names;
}

}  // namespace

std::pair<double, double> parse_view(std::string_view text)
{
    const auto comma = text.find(',');
    const auto az = to_double(text.substr(0, comma));
    const auto el =
        comma == std::string_view::npos ? std::nullopt : to_double(text.substr(comma + 1));
    if (!az || !el || *el < -90 || *el > 90) {
        throw ParamError(
            "--view expects AZIMUTH,ELEVATION in degrees (elevation in [-90, 90]), "
            "got '" +
            std::string(text) + "'");
    }
    return {*az, *el};
}

std::pair<int, int> parse_size(std::string_view text)
{
    const auto x = text.find('x');
    int w = 0, h = 0;
    bool ok = x != std::string_view::npos;
    if (ok) {
        const auto a = std::from_chars(text.data(), text.data() + x, w);
        const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
        ok = a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() &&
             b.ptr == text.data() + text.size() && w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
    }
    if (!ok) {
        throw ParamError("--size expects WIDTHxHEIGHT in pixels, each in [16, 8192], got '" +
                         std::string(text) + "'");
    }
    return {w, h};
}

const NamedField& find_vertex_field(const TriangleMesh& mesh, std::string_view name,
                                    std::string_view source)
{
    const NamedField* f = mesh.vertex_field(name);
    if (!f) {
        throw InvalidInputError(std::string(source) + ": no vertex field '" + std::string(name) +
                                "' (has: " + field_names(mesh) + ")");
    }
    return *f;
}

Image render_picture(Registry& reg, const RenderSettings& s)
{
    const TriangleMesh mesh = load_mesh(reg, s.mesh, s.overrides);
    if (!s.from.empty() && s.field.empty()) {
        throw ParamError("--from FIELDS.ply needs --field NAME");
    }
    if (!s.mapping.empty() && s.field.empty()) {
        throw ParamError("--mapping needs --field NAME (the values to map)");
    }
    if (s.field.empty()) {
        return render_mesh_picture(reg, mesh, nullptr, s);
    }
    std::optional<TriangleMesh> source_mesh;
    if (!s.from.empty()) {
        source_mesh = load_mesh(reg, s.from, s.overrides);
    }
    const TriangleMesh& source = source_mesh ? *source_mesh : mesh;
    const std::string& source_name = s.from.empty() ? s.mesh : s.from;
    const NamedField& named = find_vertex_field(source, s.field, source_name);
    if (source.n_vertices() != mesh.n_vertices()) {
        throw InvalidInputError(source_name + ": " + std::to_string(source.n_vertices()) +
                                " vertices, but " + s.mesh + " has " +
                                std::to_string(mesh.n_vertices()));
    }
    return render_mesh_picture(reg, mesh, &named, s);
}

Image render_mesh_picture(Registry& reg, const TriangleMesh& mesh, const NamedField* named,
                          const RenderSettings& s)
{
    if (named && named->values.size() != mesh.n_vertices()) {
        throw InvalidInputError(
            "field '" + named->name + "': " + std::to_string(named->values.size()) +
            " values, but the mesh has " + std::to_string(mesh.n_vertices()) + " vertices");
    }
    const HeadlessContext context;
    const MeshRenderer renderer;
    GpuMesh gpu(mesh, mesh.colors);
    std::optional<GpuMesh> extra;
    std::optional<ColorBar> bar;
    if (named) {
        ScalarField field;
        field.name = named->name;
        field.values = named->values;
        bool negative = false, positive = false;
        for (double v : field.values) {
            negative = negative || (std::isfinite(v) && v < 0);
            positive = positive || (std::isfinite(v) && v > 0);
        }
        field.kind = negative && positive ? FieldKind::Signed : FieldKind::Magnitude;
        const ComponentInfo& info = choose_mapping(reg, s.mapping, field.kind);
        const MappingOutput mapped =
            apply_mapping(reg, info, s.overrides, {.mesh = mesh, .field = field});
        gpu.set_colors(mapped.colors);
        gpu.set_offset(mapped.mesh_offset);
        if (!mapped.geometry.faces.empty()) {
            extra.emplace(mapped.geometry, mapped.geometry.colors);
        }
        bar = field_color_bar(field, mapped, summarize(field.values, vertex_areas(mesh)));
    }
    const double scale = std::clamp(s.height / 768.0, 0.75, 3.0);
    Image bar_img;
    if (bar) {
        bar_img = draw_color_bar(Font::default_font(), *bar, s.height, scale);
    }
    const int view_w = s.width - bar_img.width();
    if (view_w < 16 || bar_img.height() > s.height) {
        throw ParamError("--size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                         " leaves no room for the picture next to its colour bar");
    }
    std::vector<const GpuMesh*> meshes = {&gpu};
    Aabb box = gpu.bounds();
    if (extra) {
        meshes.push_back(&*extra);
        box = box_union(box, extra->bounds());
    }
    const Camera camera = fit_camera(box, s.azimuth, s.elevation, double(view_w) / s.height);
    DrawStyle style;
    style.shading = s.shading;
    style.wire_width = static_cast<float>(std::max(1.0, scale));
    if (s.shading == Shading::Wireframe && mesh.colors.empty() && !bar) {
        gpu.set_colors(std::vector<Rgba>(mesh.n_vertices(), Rgba{0.15f, 0.15f, 0.15f, 1}));
    }
    Image picture(s.width, s.height, {255, 255, 255, 255});
    picture.blit(render_to_image(renderer, meshes, camera, style, view_w, s.height), 0, 0);
    if (bar) {
        picture.blit(bar_img, view_w, 0);
    }
    return picture;
}

void run_render(Registry& reg, const RenderSettings& s)
{
    if (s.output.empty()) {
        throw ParamError("render needs -o OUT.png");
    }
    render_picture(reg, s).write(s.output);
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
#include "texture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::texture {
namespace {

constexpr const char* id = "mapping.texture";

// The point where level L crosses the edge (i, j), interpolated from the lower vertex index so
// that both faces of the edge compute the same bits. \pre values differ on the two sides of L.
Vec3 crossing(const TriangleMesh& mesh, const std::vector<double>& values, std::uint32_t i,
              std::uint32_t j, double level)
{
    if (j < i) {
        std::swap(i, j);
    }
    const double t = (level - values[i]) / (values[j] - values[i]);
    return mesh.positions[i] + t * (mesh.positions[j] - mesh.positions[i]);
}

Rgba surface_color(double v, const MapRange& range, const TextureSettings& s)
{
    if (!s.bands) {
        return plain_color;
    }
    return band_of(v, range, s.levels) % 2 == 0 ? light_band : dark_band;
}

}  // namespace

double contour_spacing(const MapRange& range, int levels)
{
    if (levels < 1 || !(range.hi > range.lo)) {
        return 0;
    }
    return (range.hi - range.lo) / (levels + 1);
}

std::vector<double> contour_levels(const MapRange& range, int levels)
{
    const double d = contour_spacing(range, levels);
    std::vector<double> out;
    if (d > 0) {
        for (int k = 1; k <= levels; ++k) {
            out.push_back(range.lo + k * d);
        }
    }
    return out;
}

int band_of(double v, const MapRange& range, int levels)
{
    const double d = contour_spacing(range, levels);
    if (!(d > 0)) {
        return 0;
    }
    const double b = std::floor((v - range.lo) / d);
    return static_cast<int>(std::clamp(b, 0.0, static_cast<double>(levels)));
}

std::vector<Segment> contour_segments(const TriangleMesh& mesh, const std::vector<double>& values,
                                      const std::vector<double>& levels, double overflow_threshold)
{
    std::vector<Segment> out;
    if (levels.empty()) {
        return out;
    }
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        const Face& t = mesh.faces[f];
        const double v[3] = {values[t[0]], values[t[1]], values[t[2]]};
        if (!mapping::is_valid_value(v[0], overflow_threshold) ||
            !mapping::is_valid_value(v[1], overflow_threshold) ||
            !mapping::is_valid_value(v[2], overflow_threshold)) {
            continue;
        }
        const double lo = std::min({v[0], v[1], v[2]});
        const double hi = std::max({v[0], v[1], v[2]});
        // Levels L with lo <= L < hi cross the face; the first is found by binary search.
        auto k = std::lower_bound(levels.begin(), levels.end(), lo);
        for (; k != levels.end() && *k < hi; ++k) {
            const double level = *k;
            Vec3 p[2];
            int found = 0;
            for (int e = 0; e < 3 && found < 2; ++e) {
                const int a = e, b = (e + 1) % 3;
                if ((v[a] > level) != (v[b] > level)) {
                    p[found++] = crossing(mesh, values, t[a], t[b], level);
                }
            }
            if (found == 2 && p[0] != p[1]) {
                out.push_back({p[0], p[1], f, static_cast<int>(k - levels.begin())});
            }
        }
    }
    return out;
}

void append_ribbon(TriangleMesh& out, const Segment& s, const Vec3& n, double width, double lift,
                   const Rgba& color)
{
    const Vec3 along = s.b - s.a;
    const Vec3 side_dir = cross(n, along);
    const double len = norm(side_dir);
    if (!(len > 0) || !std::isfinite(len)) {
        return;
    }
    const Vec3 side = (width / 2 / len) * side_dir;
    const Vec3 up = lift * n;
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    for (const Vec3& p : {s.a - side, s.a + side, s.b + side, s.b - side}) {
        out.positions.push_back(p + up);
        out.colors.push_back(color);
    }
    // Counter-clockwise seen from the side n points to.
    out.faces.push_back({first, first + 3, first + 2});
    out.faces.push_back({first, first + 2, first + 1});
}

MappingOutput contour_texture(const MappingInput& input, const TextureSettings& settings)
{
    mapping::check_field(input, id);
    if (settings.levels < 1) {
        throw ParamError(std::string(id) + ": levels must be at least 1, not " +
                         std::to_string(settings.levels));
    }
    const mapping::Colorized c = mapping::colorize(input.field, settings.colors);
    const MapRange& range = c.range;
    const std::vector<double> levels = contour_levels(range, settings.levels);
    const double spacing = contour_spacing(range, settings.levels);
    const auto& values = input.field.values;

    MappingOutput out;
    out.range = range;
    out.colors.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        out.colors[i] = mapping::is_valid_value(values[i], settings.colors.overflow_threshold)
                            ? surface_color(values[i], range, settings)
                            : c.colors[i];  // the special colour named in the legend
    }

    // The colour bar: the bands, and each contour value dark.
    out.ramp.resize(mapping::ramp_size);
    for (int i = 0; i < mapping::ramp_size; ++i) {
        const double t = static_cast<double>(i) / (mapping::ramp_size - 1);
        out.ramp[i] = surface_color(range.lo + t * (range.hi - range.lo), range, settings);
    }
    for (double level : levels) {
        const double t = (level - range.lo) / (range.hi - range.lo);
        out.ramp[static_cast<std::size_t>(std::lround(t * (mapping::ramp_size - 1)))] = line_color;
    }

    const double diag = bounding_box(input.mesh).diagonal();
    const double width = settings.line_width * diag;
    const double lift = settings.lift * diag;
    const std::vector<Vec3> normals = face_normals(input.mesh);
    const std::vector<Segment> segments =
        contour_segments(input.mesh, values, levels, settings.colors.overflow_threshold);
    out.geometry.positions.reserve(4 * segments.size());
    out.geometry.colors.reserve(4 * segments.size());
    out.geometry.faces.reserve(2 * segments.size());
    if (width > 0) {
        for (const Segment& s : segments) {
            const Vec3 n = normals[s.face];
            if (is_finite(n) && norm(n) > 0) {
                append_ribbon(out.geometry, s, normalized(n), width, lift, line_color);
            }
        }
    }

    const std::string name = mapping::legend_field_name(input.field);
    const std::string units = input.field.unit.empty() ? "units of " + name : input.field.unit;
    if (spacing > 0) {
        out.legend.push_back(
            {line_color, "contours every " + mapping::legend_number(spacing) + " (" + units + ")"});
    } else {
        out.legend.push_back({line_color, "contours: none (" + name + " spans no range)"});
    }
    for (LegendEntry e : c.legend) {
        e.label += ", no contours";
        out.legend.push_back(std::move(e));
    }
    return out;
}

}  // namespace meshdiff::texture

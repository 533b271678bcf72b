// SPDX-License-Identifier: MIT
#include "glyph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mapping_normals.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::glyph {
namespace {

constexpr const char* id = "mapping.glyph";

// The faces of the box with corners k = a + 2b + 4c at base ± u, ± w, + c·length·dir: two
// triangles per side, counter-clockwise seen from outside, since (u, w, dir) is right-handed.
// clang-format off
constexpr std::uint32_t box_faces[12][3] = {
    {0, 2, 3}, {0, 3, 1},  // bottom (-dir)
    {4, 5, 7}, {4, 7, 6},  // top (+dir)
    {0, 1, 5}, {0, 5, 4},  // -w
    {2, 6, 7}, {2, 7, 3},  // +w
    {0, 4, 6}, {0, 6, 2},  // -u
    {1, 3, 7}, {1, 7, 5},  // +u
};
// clang-format on

}  // namespace

bool passes_filters(double v, const GlyphSettings& settings)
{
    if (!mapping::is_valid_value(v, settings.colors.overflow_threshold) || v == 0) {
        return false;
    }
    const double a = std::abs(v);
    return a >= settings.high_pass && a <= settings.low_pass;
}

void append_box(TriangleMesh& out, const Vec3& base, const Vec3& dir, double length, double width,
                const Rgba& color)
{
    // The coordinate axis least aligned with dir gives a stable perpendicular.
    Vec3 axis{1, 0, 0};
    if (std::abs(dir.y) < std::abs(dir.x) && std::abs(dir.y) <= std::abs(dir.z)) {
        axis = {0, 1, 0};
    } else if (std::abs(dir.z) < std::abs(dir.x) && std::abs(dir.z) < std::abs(dir.y)) {
        axis = {0, 0, 1};
    }
    const Vec3 u = normalized(cross(dir, axis));
    const Vec3 w = cross(dir, u);
    const double h = width / 2;
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    for (int k = 0; k < 8; ++k) {
        out.positions.push_back(base + ((k & 1) ? h : -h) * u + ((k & 2) ? h : -h) * w +
                                ((k & 4) ? length : 0.0) * dir);
        out.colors.push_back(color);
    }
    for (const auto& f : box_faces) {
        out.faces.push_back({first + f[0], first + f[1], first + f[2]});
    }
}

MappingOutput box_glyphs(const MappingInput& input, const GlyphSettings& settings)
{
    mapping::check_field(input, id);
    const std::vector<Vec3> normals = mapping_unit_normals(input, id);
    mapping::Colorized c = mapping::colorize(input.field, settings.colors);
    MappingOutput out;
    mapping::set_colour_bar(out, c);

    const double diag = bounding_box(input.mesh).diagonal();
    const double longest = settings.scale * diag;
    const double width = settings.width * diag;
    const double m = std::max(std::abs(c.range.lo), std::abs(c.range.hi));
    const auto& values = input.field.values;
    out.colors.assign(values.size(), base_mesh_color);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        if (!mapping::is_valid_value(v, settings.colors.overflow_threshold)) {
            out.colors[i] = c.colors[i];  // the special colour named in the legend
            continue;
        }
        if (!passes_filters(v, settings) || normals[i] == Vec3{} || longest <= 0 || width <= 0) {
            continue;
        }
        // note: a value beyond the colour range clamps, like its colour; m == 0 means every
        // value of the range is zero, so any non-zero one lies beyond it.
        const double length = m > 0 ? longest * std::min(std::abs(v), m) / m : longest;
        const Vec3 dir = v > 0 ? normals[i] : -normals[i];
        append_box(out.geometry, input.mesh.positions[i], dir, length, width, c.colors[i]);
        ++out.glyph_count;
    }
    return out;
}

}  // namespace meshdiff::glyph

// SPDX-License-Identifier: MIT
#include "perturbation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "mapping_normals.h"
#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff::perturbation {
namespace {

constexpr const char* id = "mapping.perturbation";

}  // namespace

double bump_height(double v, double m, double diag, const PerturbationSettings& settings)
{
    const double tallest = settings.scale * diag;
    const double a = std::abs(v);
    if (a == 0 || !(tallest > 0)) {
        return 0;
    }
    const double h = m > 0 ? tallest * std::min(a, m) / m : tallest;
    return settings.signed_values && v < 0 ? -h : h;
}

MappingOutput displace(const MappingInput& input, const PerturbationSettings& settings)
{
    mapping::check_field(input, id);
    const std::vector<Vec3> normals = mapping_unit_normals(input, id);
    mapping::ColormapSettings cs = settings.colors;
    if (settings.colormap) {
        cs.colormap = *settings.colormap;
    }
    mapping::Colorized c = mapping::colorize(input.field, cs);
    MappingOutput out;
    out.range = c.range;
    if (settings.colormap) {
        out.ramp = c.ramp;
    } else {
        out.ramp.assign(mapping::ramp_size, plain_color);
    }

    const double diag = bounding_box(input.mesh).diagonal();
    const double m = std::max(std::abs(c.range.lo), std::abs(c.range.hi));
    const auto& values = input.field.values;
    const std::size_t n = values.size();
    TriangleMesh& g = out.geometry;
    g.positions = input.mesh.positions;
    g.faces = input.mesh.faces;
    g.colors.resize(n);
    out.colors.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double v = values[i];
        if (!mapping::is_valid_value(v, cs.overflow_threshold)) {
            g.colors[i] = c.colors[i];  // the special colour named in the legend; not moved
        } else {
            g.colors[i] = settings.colormap ? c.colors[i] : plain_color;
            g.positions[i] += bump_height(v, m, diag, settings) * normals[i];
        }
        out.colors[i] = {g.colors[i].r, g.colors[i].g, g.colors[i].b, 0.0f};
    }

    // The legend: what a unit of the field is in bump height, then the undisplaced values.
    const Rgba swatch = settings.colormap ? c.ramp.back() : plain_color;
    const std::string name = mapping::legend_field_name(input.field);
    const std::string unit = input.field.unit.empty() ? "" : " (" + input.field.unit + ")";
    const double tallest = settings.scale * diag;
    std::string scale_line;
    if (!(tallest > 0)) {
        scale_line = "bump height: none (scale 0)";
    } else if (m > 0) {
        scale_line = "bump height: 1 unit of " + name + unit + " = " +
                     mapping::legend_number(tallest / m) + " mesh units";
    } else {
        // A range of zeros (range=percentile on a sparse field): any other value is beyond it.
        scale_line =
            "bump height: none at 0, " + mapping::legend_number(tallest) + " mesh units elsewhere";
    }
    if (!settings.signed_values) {
        scale_line += ", |v| outward";
    }
    out.legend.push_back({swatch, scale_line});
    for (LegendEntry e : c.legend) {
        e.label += ", not displaced";
        out.legend.push_back(std::move(e));
    }
    return out;
}

}  // namespace meshdiff::perturbation

// SPDX-License-Identifier: MIT
#include "colorize.h"

#include <cmath>
#include <cstdio>

#include "meshdiff/errors.h"

namespace meshdiff::mapping {
namespace {

std::string vertices(std::size_t n)
{
    return std::to_string(n) + (n == 1 ? " vertex" : " vertices");
}

int hex_digit(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

}  // namespace

std::vector<ParamSpec> colormap_param_specs(bool with_colormap, ColormapId default_map)
{
    std::vector<ParamSpec> p;
    if (with_colormap) {
        p.push_back({.key = "colormap",
                     .label = "Colormap",
                     .help = "The map that colours the values: the paper's rainbow (blue-green-"
                             "red) or gray for unsigned differences, white_black_white or "
                             "red_black_green for signed ones, or viridis, cividis, coolwarm.",
                     .type = ParamType::Choice,
                     .default_value = std::string(colormap_name(default_map)),
                     .choices = colormap_names()});
    }
    p.push_back({.key = "reverse",
                 .label = "Reverse",
                 .help = "Read the colormap from its high end: the highest value takes the "
                         "colour of the lowest.",
                 .type = ParamType::Bool,
                 .default_value = false});
    p.push_back({.key = "range",
                 .label = "Range",
                 .help = "data: min..max of the finite, non-overflowed values (the paper's "
                         "dynamic scaling); fixed:LO,HI: a range given by hand, shared across "
                         "meshes; percentile:P: clip at the P-th and (100-P)-th percentiles, "
                         "0 <= P < 50. Values outside the range clamp to its ends.",
                 .type = ParamType::String,
                 .default_value = std::string("data")});
    p.push_back({.key = "centre",
                 .label = "Centre signed fields",
                 .help = "For a signed field, widen the range to [-m, m] with m = max(|lo|, "
                         "|hi|), so that zero takes the middle colour of the map.",
                 .type = ParamType::Bool,
                 .default_value = true});
    p.push_back({.key = "overflow_threshold",
                 .label = "Overflow threshold",
                 .help = "Values whose magnitude exceeds this (the paper's MAX) are left out of "
                         "the range and drawn in the overflow colour, magenta; NaN and infinite "
                         "values are drawn in brown. Both are counted in the legend.",
                 .type = ParamType::Double,
                 .default_value = default_overflow_threshold,
                 .min = 0.0,
                 .advanced = true});
    return p;
}

ColormapSettings colormap_settings(const ParamSet& params, const ColormapId* fixed_map)
{
    ColormapSettings s;
    s.colormap = fixed_map ? *fixed_map : parse_colormap(params.get<std::string>("colormap"));
    s.reverse = params.get<bool>("reverse");
    s.range = parse_range(params.get<std::string>("range"));
    s.centre = params.get<bool>("centre");
    s.overflow_threshold = params.get<double>("overflow_threshold");
    return s;
}

Colorized colorize(const ScalarField& field, const ColormapSettings& settings)
{
    Colorized c;
    c.centred = settings.centre && field.kind == FieldKind::Signed;
    c.range = resolve_range(field.values, settings.range, c.centred, settings.overflow_threshold);
    c.ramp = ramp(settings.colormap, settings.reverse, ramp_size);
    c.colors.reserve(field.values.size());
    for (double v : field.values) {
        if (!std::isfinite(v)) {
            ++c.nonfinite;
            c.colors.push_back(nonfinite_color);
        } else if (std::abs(v) > settings.overflow_threshold) {
            ++c.overflow;
            c.colors.push_back(overflow_color);
        } else {
            c.colors.push_back(sample(settings.colormap, position(c, v), settings.reverse));
        }
    }
    if (c.overflow > 0) {
        char threshold[32];
        std::snprintf(threshold, sizeof threshold, "%g", settings.overflow_threshold);
        c.legend.push_back({overflow_color, "overflow (|v| > " + std::string(threshold) +
                                                "): " + vertices(c.overflow)});
    }
    if (c.nonfinite > 0) {
        c.legend.push_back(
            {nonfinite_color, "undefined (NaN or infinite): " + vertices(c.nonfinite)});
    }
    return c;
}

void set_colour_bar(MappingOutput& out, const Colorized& c)
{
    out.range = c.range;
    out.ramp = c.ramp;
    out.legend.insert(out.legend.end(), c.legend.begin(), c.legend.end());
}

void check_field(const MappingInput& input, std::string_view mapping_id)
{
    const std::string id(mapping_id);
    if (input.field.location != Location::Vertex) {
        throw InvalidInputError(id + ": field '" + input.field.name +
                                "' is a face field; mappings colour vertex fields");
    }
    if (input.field.values.size() != input.mesh.n_vertices()) {
        throw InvalidInputError(id + ": field '" + input.field.name + "' has " +
                                std::to_string(input.field.values.size()) +
                                " values, but the mesh has " +
                                std::to_string(input.mesh.n_vertices()) + " vertices");
    }
}

Rgba parse_hex_color(std::string_view key, std::string_view text)
{
    std::string_view s = text;
    if (!s.empty() && s.front() == '#') {
        s.remove_prefix(1);
    }
    int channel[4] = {0, 0, 0, 255};
    bool ok = s.size() == 6 || s.size() == 8;
    for (std::size_t i = 0; ok && i < s.size(); i += 2) {
        const int hi = hex_digit(s[i]);
        const int lo = hex_digit(s[i + 1]);
        ok = hi >= 0 && lo >= 0;
        channel[i / 2] = hi * 16 + lo;
    }
    if (!ok) {
        throw ParamError(std::string(key) + ": '" + std::string(text) +
                         "' is not a colour #rrggbb or #rrggbbaa");
    }
    return {static_cast<float>(channel[0] / 255.0), static_cast<float>(channel[1] / 255.0),
            static_cast<float>(channel[2] / 255.0), static_cast<float>(channel[3] / 255.0)};
}

std::string legend_number(double v)
{
    char s[32];
    std::snprintf(s, sizeof s, "%.3g", v);
    return s;
}

std::string legend_field_name(const ScalarField& field)
{
    return field.name.empty() ? std::string("the field") : field.name;
}

}  // namespace meshdiff::mapping

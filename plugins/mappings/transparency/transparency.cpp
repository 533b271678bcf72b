// SPDX-License-Identifier: MIT
#include "transparency.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "meshdiff/errors.h"

namespace meshdiff::transparency {

double alpha_at(double s, const TransparencySettings& settings)
{
    return settings.min_alpha + (settings.max_alpha - settings.min_alpha) *
                                    std::pow(std::clamp(s, 0.0, 1.0), settings.gamma);
}

MappingOutput fade_by_value(const MappingInput& input, const TransparencySettings& settings)
{
    mapping::check_field(input, "mapping.transparency");
    if (settings.min_alpha > settings.max_alpha) {
        throw ParamError("mapping.transparency: min_alpha (" + std::to_string(settings.min_alpha) +
                         ") is greater than max_alpha (" + std::to_string(settings.max_alpha) +
                         ")");
    }
    mapping::Colorized c = mapping::colorize(input.field, settings.colors);
    MappingOutput out;
    mapping::set_colour_bar(out, c);
    const bool is_signed = input.field.kind == FieldKind::Signed;
    const double m = std::max(std::abs(c.range.lo), std::abs(c.range.hi));
    const auto& values = input.field.values;
    out.colors = std::move(c.colors);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        double s = 1;  // special values stay fully visible
        if (mapping::is_valid_value(v, settings.colors.overflow_threshold)) {
            if (is_signed) {
                s = m > 0 ? std::min(std::abs(v) / m, 1.0) : (v == 0 ? 0.0 : 1.0);
            } else {
                s = mapping::normalize(v, c.range, false);
            }
        }
        out.colors[i].a = static_cast<float>(alpha_at(s, settings));
    }
    return out;
}

}  // namespace meshdiff::transparency

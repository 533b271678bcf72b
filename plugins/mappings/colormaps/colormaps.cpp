// SPDX-License-Identifier: MIT
#include "colormaps.h"

#include <string>

namespace meshdiff::colormaps {

MappingOutput pseudo_color(const MappingInput& input, const mapping::ColormapSettings& settings)
{
    mapping::check_field(input,
                         "mapping." + std::string(mapping::colormap_name(settings.colormap)));
    mapping::Colorized c = mapping::colorize(input.field, settings);
    MappingOutput out;
    mapping::set_colour_bar(out, c);
    out.colors = std::move(c.colors);
    return out;
}

}  // namespace meshdiff::colormaps

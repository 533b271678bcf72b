// SPDX-License-Identifier: MIT
// Adapter: registers mapping.texture.
#include "meshdiff/plugin.h"
#include "texture.h"

namespace {

using namespace meshdiff;

class TextureMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        texture::TextureSettings s;
        s.colors.range = mapping::parse_range(params.get<std::string>("range"));
        s.colors.centre = params.get<bool>("centre");
        s.colors.overflow_threshold = params.get<double>("overflow_threshold");
        s.levels = static_cast<int>(params.get<std::int64_t>("levels"));
        s.line_width = params.get<double>("line_width");
        s.lift = params.get<double>("lift");
        s.bands = params.get<bool>("bands");
        return texture::contour_texture(input, s);
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "levels",
         .label = "Contour levels",
         .help = "Number of iso-contour lines, at evenly spaced values inside the range (they "
                 "cut it into levels + 1 bands of equal width).",
         .type = ParamType::Int,
         .default_value = std::int64_t{10},
         .min = 1.0,
         .max = 1000.0,
         .unit = Unit::Count},
        {.key = "line_width",
         .label = "Line width",
         .help = "Width of the contour ribbons as a fraction of the bounding-box diagonal.",
         .type = ParamType::Double,
         .default_value = 0.003,
         .min = 1e-6,
         .max = 0.1,
         .unit = Unit::RelativeToDiagonal},
        {.key = "bands",
         .label = "Bands",
         .help = "Colour the surface in light and dark grey bands that alternate from one "
                 "contour to the next; off: plain light grey.",
         .type = ParamType::Bool,
         .default_value = true},
        {.key = "lift",
         .label = "Line lift",
         .help = "How far the ribbons float above their faces, along the face normal, as a "
                 "fraction of the bounding-box diagonal (keeps them in front of the surface "
                 "in the depth test).",
         .type = ParamType::Double,
         .default_value = 0.0005,
         .min = 0.0,
         .max = 0.01,
         .unit = Unit::RelativeToDiagonal,
         .advanced = true},
    };
    // The range settings of the colour mappings; the colormap's `reverse` has no use here.
    for (auto& s : mapping::colormap_param_specs(false)) {
        if (s.key != "reverse") {
            p.push_back(std::move(s));
        }
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.texture",
         .display_name = "Contour texture",
         .description = "The paper's surface texture (§4) as a pattern that reads in grey "
                        "print: iso-contour lines of the value drawn as thin ribbons on the "
                        "faces, at evenly spaced levels over the range, between light and dark "
                        "alternating bands.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new TextureMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

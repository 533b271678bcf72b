// SPDX-License-Identifier: MIT
// Adapter: registers mapping.glyph.
#include "glyph.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class GlyphMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        glyph::GlyphSettings s;
        s.colors = mapping::colormap_settings(params);
        s.scale = params.get<double>("scale");
        s.width = params.get<double>("width");
        s.high_pass = params.get<double>("high_pass");
        s.low_pass = params.get<double>("low_pass");
        return glyph::box_glyphs(input, s);
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "scale",
         .label = "Glyph length",
         .help = "Length of the longest glyph as a fraction of the bounding-box diagonal; the "
                 "others are proportional to their values (clamped to the colour range).",
         .type = ParamType::Double,
         .default_value = 0.05,
         .min = 1e-6,
         .max = 10.0,
         .unit = Unit::RelativeToDiagonal},
        {.key = "width",
         .label = "Glyph width",
         .help = "Side of the square cross-section of each box, as a fraction of the "
                 "bounding-box diagonal.",
         .type = ParamType::Double,
         .default_value = 0.005,
         .min = 1e-6,
         .max = 1.0,
         .unit = Unit::RelativeToDiagonal},
        {.key = "high_pass",
         .label = "High-pass threshold",
         .help = "The paper's high-pass filter: glyphs whose |value| is below this are hidden "
                 "(field units; 0 hides none).",
         .type = ParamType::Double,
         .default_value = 0.0,
         .min = 0.0},
        {.key = "low_pass",
         .label = "Low-pass threshold",
         .help = "The paper's low-pass filter: glyphs whose |value| is above this are hidden "
                 "(field units; the default, the overflow threshold, hides none).",
         .type = ParamType::Double,
         .default_value = default_overflow_threshold,
         .min = 0.0},
    };
    for (auto& s : mapping::colormap_param_specs(true)) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.glyph",
         .display_name = "Box glyphs",
         .description = "The paper's box glyphs (§4): at each vertex a box sticks out of the "
                        "surface along the vertex normal (inward for negative values), its "
                        "length proportional to the value and its colour from a colormap; "
                        "high-pass and low-pass filters hide glyphs below or above a value.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new GlyphMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

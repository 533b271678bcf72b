// SPDX-License-Identifier: MIT
// Adapter: registers mapping.overlay.
#include "colorize.h"
#include "meshdiff/plugin.h"
#include "overlay.h"

namespace {

using namespace meshdiff;

class OverlayMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        overlay::OverlaySettings s;
        s.base_color =
            mapping::parse_hex_color("base_color", params.get<std::string>("base_color"));
        s.other_color =
            mapping::parse_hex_color("other_color", params.get<std::string>("other_color"));
        s.other_color.a = static_cast<float>(params.get<double>("other_alpha"));
        return overlay::overlay_meshes(input, s);
    }
};

std::vector<ParamSpec> params()
{
    return {
        {.key = "base_color",
         .label = "BASE colour",
         .help = "Colour of BASE (the mesh the field lives on) as #rrggbb or #rrggbbaa.",
         .type = ParamType::String,
         .default_value = std::string("#4a90d9")},
        {.key = "other_color",
         .label = "OTHER colour",
         .help = "Colour of OTHER as #rrggbb; its opacity comes from other_alpha.",
         .type = ParamType::String,
         .default_value = std::string("#e8743b")},
        {.key = "other_alpha",
         .label = "OTHER opacity",
         .help = "Opacity of OTHER, so that BASE shows through where it lies behind.",
         .type = ParamType::Double,
         .default_value = 0.5,
         .min = 0.0,
         .max = 1.0},
    };
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.overlay",
         .display_name = "Overlay",
         .description = "The paper's overlay (§4): both meshes in one view, each in its own "
                        "colour, registered by moving each mesh's geometric centre (the mean of "
                        "its vertex positions) to the origin.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new OverlayMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

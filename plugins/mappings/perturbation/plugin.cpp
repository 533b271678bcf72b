// SPDX-License-Identifier: MIT
// Adapter: registers mapping.perturbation.
#include "meshdiff/plugin.h"
#include "perturbation.h"

namespace {

using namespace meshdiff;

class PerturbationMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        perturbation::PerturbationSettings s;
        const std::string color = params.get<std::string>("color");
        if (color != "none") {
            s.colormap = mapping::parse_colormap(color);
        }
        const mapping::ColormapId map = s.colormap.value_or(mapping::ColormapId::Gray);
        s.colors = mapping::colormap_settings(params, &map);
        s.scale = params.get<double>("scale");
        s.signed_values = params.get<bool>("signed");
        return perturbation::displace(input, s);
    }
};

std::vector<ParamSpec> params()
{
    std::vector<std::string> colors = {"none"};
    for (const std::string& name : mapping::colormap_names()) {
        colors.push_back(name);
    }
    std::vector<ParamSpec> p = {
        {.key = "scale",
         .label = "Bump height",
         .help = "Height of the bump of the field's largest |value| (the largest magnitude of "
                 "the range), as a fraction of the bounding-box diagonal; the others are "
                 "proportional to their values (clamped to the range).",
         .type = ParamType::Double,
         .default_value = 0.05,
         .min = 0.0,
         .max = 10.0,
         .unit = Unit::RelativeToDiagonal},
        {.key = "signed",
         .label = "Signed bumps",
         .help = "On: positive values push the surface outward along the vertex normal and "
                 "negative ones inward; off: every vertex moves outward by its |value|.",
         .type = ParamType::Bool,
         .default_value = true},
        {.key = "color",
         .label = "Colour",
         .help = "none: the displaced surface is plain light grey, shaded by the renderer; or a "
                 "colormap (rainbow, gray, white_black_white, red_black_green, viridis, cividis, "
                 "coolwarm) that also colours it by the value.",
         .type = ParamType::Choice,
         .default_value = std::string("none"),
         .choices = colors},
    };
    for (auto& s : mapping::colormap_param_specs(false)) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.perturbation",
         .display_name = "Surface perturbation",
         .description = "The paper's surface perturbation (§4): the mesh is drawn displaced "
                        "along its vertex normals by the value, so that differences show as "
                        "bumps (dents for negative values), plain grey or coloured by a "
                        "colormap; undefined and overflowed values stay in place.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new PerturbationMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

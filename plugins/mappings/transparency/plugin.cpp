// SPDX-License-Identifier: MIT
// Adapter: registers mapping.transparency.
#include "meshdiff/plugin.h"
#include "transparency.h"

namespace {

using namespace meshdiff;

class TransparencyMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        transparency::TransparencySettings s;
        s.colors = mapping::colormap_settings(params);
        s.min_alpha = params.get<double>("min_alpha");
        s.max_alpha = params.get<double>("max_alpha");
        s.gamma = params.get<double>("gamma");
        return transparency::fade_by_value(input, s);
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "min_alpha",
         .label = "Minimum opacity",
         .help = "Opacity of the lowest difference (0 = invisible); must not exceed max_alpha.",
         .type = ParamType::Double,
         .default_value = 0.1,
         .min = 0.0,
         .max = 1.0},
        {.key = "max_alpha",
         .label = "Maximum opacity",
         .help = "Opacity of the highest difference and of overflowed or undefined values.",
         .type = ParamType::Double,
         .default_value = 1.0,
         .min = 0.0,
         .max = 1.0},
        {.key = "gamma",
         .label = "Gamma",
         .help = "Opacity = min + (max - min) * s^gamma for a difference at strength s in "
                 "[0, 1]; above 1 fades more of the low differences.",
         .type = ParamType::Double,
         .default_value = 1.0,
         .min = 0.01,
         .max = 100.0},
    };
    for (auto& s : mapping::colormap_param_specs(true)) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.transparency",
         .display_name = "Transparency",
         .description = "The paper's transparency mapping (§4): each vertex is coloured by a "
                        "colormap and its opacity grows with the difference, so regions where "
                        "the meshes agree fade out.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new TransparencyMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

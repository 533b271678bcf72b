// SPDX-License-Identifier: MIT
// Adapter: registers mapping.animation.
#include "animation.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class AnimationMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        animation::AnimationSettings s;
        s.colors = mapping::colormap_settings(params);
        s.mode = params.get<std::string>("mode") == "blend" ? animation::Mode::Blend
                                                            : animation::Mode::Reveal;
        s.descending = params.get<std::string>("order") == "descending";
        return animation::animate(input, s);
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "mode",
         .label = "Mode",
         .help = "reveal: vertices appear in the order of their values (the paper's ranked "
                 "animation); blend: every vertex moves to its comparison pair on OTHER.",
         .type = ParamType::Choice,
         .default_value = std::string("reveal"),
         .choices = {"reveal", "blend"}},
        {.key = "order",
         .label = "Order",
         .help = "reveal: descending shows the largest differences first, ascending the "
                 "smallest; signed fields are ranked by magnitude, ties by vertex index.",
         .type = ParamType::Choice,
         .default_value = std::string("descending"),
         .choices = {"descending", "ascending"}},
    };
    for (auto& s : mapping::colormap_param_specs(true)) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_mapping(
        {.id = "mapping.animation",
         .display_name = "Ranked animation",
         .description = "The paper's ranked animation (§4): each vertex gets a reveal time in "
                        "[0, 1] by the rank of its difference, or a blend target (its "
                        "comparison pair on OTHER); colours from a colormap. The renderer "
                        "writes the frames.",
         .version = "1.0",
         .params = params()},
        [] { return std::unique_ptr<Mapping>(new AnimationMapping); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

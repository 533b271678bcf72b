// SPDX-License-Identifier: MIT
// Adapter: registers the seven colormap mappings of one library.
#include "colormaps.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;
using mapping::ColormapId;

template <ColormapId Id>
class ColormapMapping final : public Mapping
{
public:
    MappingOutput map(const MappingInput& input, const ParamSet& params) const override
    {
        const ColormapId id = Id;
        return colormaps::pseudo_color(input, mapping::colormap_settings(params, &id));
    }
};

template <ColormapId Id>
std::unique_ptr<Mapping> make()
{
    return std::unique_ptr<Mapping>(new ColormapMapping<Id>);
}

struct Entry
{
    ColormapId id;
    const char* display_name;
    const char* description;
    MappingFactory factory;
};

void register_components(Registrar& r)
{
    const Entry entries[] = {
        {ColormapId::Rainbow, "Rainbow colormap",
         "The paper's map for unsigned differences (§4): blue for low, green, red for high "
         "values, the saturated hue ramp 240° to 0°, dynamically scaled to the data.",
         &make<ColormapId::Rainbow>},
        {ColormapId::Gray, "Gray colormap",
         "The paper's gray-shade map for unsigned differences (§4): black for low, white for "
         "high values.",
         &make<ColormapId::Gray>},
        {ColormapId::WhiteBlackWhite, "White-black-white colormap",
         "The paper's gray-shade map for signed differences (§4): white for negative, black for "
         "zero, white for positive values; signed fields are centred on zero.",
         &make<ColormapId::WhiteBlackWhite>},
        {ColormapId::RedBlackGreen, "Red-black-green colormap",
         "The paper's map for signed differences (§4): red for negative, black for zero, green "
         "for positive values; signed fields are centred on zero.",
         &make<ColormapId::RedBlackGreen>},
        {ColormapId::Viridis, "Viridis colormap",
         "Perceptually uniform dark blue to yellow map, matplotlib's 256-entry table (van der "
         "Walt and Smith, 2015).",
         &make<ColormapId::Viridis>},
        {ColormapId::Cividis, "Cividis colormap",
         "Perceptually uniform blue to yellow map readable with colour-vision deficiency, "
         "matplotlib's 256-entry table (Nunez, Anderton and Renslow, 2018).",
         &make<ColormapId::Cividis>},
        {ColormapId::Coolwarm, "Cool-warm colormap",
         "Moreland's diverging blue-white-red map (Diverging Color Maps for Scientific "
         "Visualization, 2009), 33 control points; for signed fields centred on zero.",
         &make<ColormapId::Coolwarm>},
    };
    for (const Entry& e : entries) {
        r.add_mapping({.id = "mapping." + std::string(mapping::colormap_name(e.id)),
                       .display_name = e.display_name,
                       .description = e.description,
                       .version = "1.0",
                       .params = mapping::colormap_param_specs(false)},
                      e.factory);
    }
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

// Adapter: declares template_kind.template_name and its parameters, and registers it.
#include <meshdiff/plugin.h>
#include <meshdiff/stats.h>

#include "template_name.h"

namespace {

using namespace meshdiff;

class TemplateName final : public Mapping
{
public:
    MappingOutput map(const MappingInput& in, const ParamSet& params) const override
    {
        return template_name::map(in.field.values, params.get<double>("threshold"),
                                  params.get<double>("overflow_threshold"));
    }
};

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(
    TemplateName,
    {.id = "mapping.template_name",
     .display_name = "Template Title",
     .description = "Two colours split at a threshold (a template: replace it).",
     .version = "0.1",
     .params = {{.key = "threshold",
                 .label = "Threshold",
                 .help = "Values up to it are blue, above it red.",
                 .type = ParamType::Double,
                 .default_value = 0.0,
                 .unit = Unit::Length},
                {.key = "overflow_threshold",
                 .label = "Overflow threshold",
                 .help = "Values of larger magnitude are drawn magenta (DESIGN §3's MAX).",
                 .type = ParamType::Double,
                 .default_value = default_overflow_threshold,
                 .min = 0.0,
                 .max = 1e300}}})

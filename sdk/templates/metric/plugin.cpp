// Adapter: declares template_kind.template_name and registers it.
#include <meshdiff/plugin.h>

#include "template_name.h"

namespace {

using namespace meshdiff;

class TemplateName final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        MetricContributions c;
        c.summary = {{"field", "Template Title", "length", Better::Lower}};
        c.quality = {{"field.mean", "Template Title mean", "length", Better::Lower}};
        c.gui = c.summary;
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet&, Progress& progress) const override
    {
        MetricResult r;
        r.fields.push_back({{.name = "template_name",
                             .label = "Template Title",
                             .unit = "length",
                             .values = template_name::compute(cmp, progress)},
                            "field"});
        return r;
    }
};

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(TemplateName,
                          {.id = "metric.template_name",
                           .display_name = "Template Title",
                           .description = "Distance of each BASE vertex to its comparison "
                                          "point on OTHER (a template: replace it).",
                           .version = "0.1"})

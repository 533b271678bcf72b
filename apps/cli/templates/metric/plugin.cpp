// Adapter: declares @kind@.@name@ and registers it.
#include <meshdiff/plugin.h>

#include "@name@.h"

namespace {

using namespace meshdiff;

class @Name @final : public Metric{public : MetricContributions contributions(const ParamSet&)
                                       const override{MetricContributions c;
c.summary = {{"field", "@title@", "length", Better::Lower}};
c.quality = {{"field.mean", "@title@ mean", "length", Better::Lower}};
c.gui = c.summary;
return c;
}  // namespace

MetricResult compute(const Comparison& cmp, const ParamSet&, Progress& progress) const override
{
    MetricResult r;
    r.fields.push_back({{.name = "@name@",
                         .label = "@title@",
                         .unit = "length",
                         .values = @name @ ::compute(cmp, progress)},
                        "field"});
    return r;
}
}
;

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(@Name @, {.id = "metric.@name@",
                                    .display_name = "@title@",
                                    .description = "Distance of each BASE vertex to its comparison "
                                                   "point on OTHER (a template: replace it).",
                                    .version = "0.1"})

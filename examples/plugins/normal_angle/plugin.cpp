// SPDX-License-Identifier: MIT
// Adapter: declares metric.normal_angle and registers it.
#include <meshdiff/comparison.h>
#include <meshdiff/plugin.h>

#include "normal_angle.h"

namespace {

using namespace meshdiff;

class NormalAngle final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        MetricContributions c;
        c.summary = {{"field", "normal angle", "degrees", Better::Lower}};
        c.quality = {{"field.mean", "normal angle mean", "degrees", Better::Lower},
                     {"field.max", "normal angle max", "degrees", Better::Lower}};
        c.gui = c.summary;
        c.figures = {"normal_angle"};
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet&, Progress& progress) const override
    {
        const auto pairs = cmp.pairs(NormalCheck::Count, progress);
        MetricResult r;
        r.fields.push_back({{.name = "normal_angle",
                             .label = "Angle between the normals of BASE and OTHER",
                             .unit = "degrees",
                             .values = normal_angle::angles_deg(
                                 cmp.base_vertex_normals(), cmp.other(), cmp.other_vertex_normals(),
                                 pairs, cmp.threads(), progress)},
                            "field"});
        return r;
    }
};

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(NormalAngle,
                          {.id = "metric.normal_angle",
                           .display_name = "Normal angle",
                           .description = "Angle in degrees between BASE's vertex normal and "
                                          "OTHER's normal at the comparison point (OTHER's "
                                          "vertex normals blended barycentrically there).",
                           .version = "1.0"})

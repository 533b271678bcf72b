// SPDX-License-Identifier: MIT
// Adapter: registers metric.gaussian_curvature.
#include "curvature_result.h"
#include "gaussian_curvature.h"
#include "meshdiff/correspondence.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

const curvature::FieldNaming naming{"gaussian_curvature", "Gaussian curvature", "1/length^2", true};

class GaussianCurvatureMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        return curvature::curvature_contributions(naming, "Gaussian");
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        check_mesh(cmp.base(), "BASE");
        check_mesh(cmp.other(), "OTHER");
        // The neighbourhoods the three curvature metrics share (built by the first of them).
        const auto base_nb = curvature::shared_neighbourhood(cmp, cmp.base());
        const auto base = curvature::gaussian_curvature(*base_nb, cmp.threads());
        progress.check(0.25, "gaussian curvature of BASE");
        const auto other_nb = curvature::shared_neighbourhood(cmp, cmp.other());
        const auto other = curvature::gaussian_curvature(*other_nb, cmp.threads());
        progress.check(0.5, "gaussian curvature of OTHER");
        MetricResult r;
        curvature::append_paired_fields(r, cmp, params, progress, naming, base, other);
        curvature::append_flags(r, naming, base_nb->flags(), other_nb->flags());
        return r;
    }
};

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.gaussian_curvature",
         .display_name = "Gaussian curvature",
         .description = "Per vertex of both meshes: the angle deficit 2pi - sum of the incident "
                        "corner angles (pi - sum on a boundary; paper §3.2, eq. 2) divided by a "
                        "third of the incident triangle area, K = 3 dtheta / A (eq. 3, rho = 3), "
                        "so a sphere of radius r gives 1/r^2. OTHER's values are read at the "
                        "comparison pairs (paper §3.4) and differenced. Degenerate and "
                        "unreferenced vertices are NaN and counted under flagged.*.",
         .version = "1.0",
         .params = pair_param_specs(),
         .bytes_per_face = 30},
        [] { return std::unique_ptr<Metric>(new GaussianCurvatureMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

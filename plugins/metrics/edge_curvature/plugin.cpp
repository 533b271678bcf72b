// SPDX-License-Identifier: MIT
// Adapter: registers metric.edge_curvature.
#include "curvature_result.h"
#include "edge_curvature.h"
#include "meshdiff/correspondence.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

const curvature::FieldNaming naming{"edge_curvature", "Edge curvature", "", false};

class EdgeCurvatureMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        return curvature::curvature_contributions(naming, "edge");
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        check_mesh(cmp.base(), "BASE");
        check_mesh(cmp.other(), "OTHER");
        const double eta = params.get<double>("eta");
        curvature::CurvatureFlags base_flags, other_flags;
        // The neighbourhoods the three curvature metrics share (built by the first of them).
        // The face normals are computed on the way, as meshdiff::face_normals computes them:
        // no metric but this one reads BASE's, and an array of them is 24 bytes a face.
        const auto base = curvature::edge_curvature(
            *curvature::shared_neighbourhood(cmp, cmp.base()), eta, base_flags, cmp.threads());
        progress.check(0.25, "edge curvature of BASE");
        const auto other = curvature::edge_curvature(
            *curvature::shared_neighbourhood(cmp, cmp.other()), eta, other_flags, cmp.threads());
        progress.check(0.5, "edge curvature of OTHER");
        MetricResult r;
        curvature::append_paired_fields(r, cmp, params, progress, naming, base, other);
        curvature::append_flags(r, naming, base_flags, other_flags, true);
        return r;
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "eta",
         .label = "Eta",
         .help = "The constant eta of eq. 5 that keeps 1 / (pi - angle + eta) finite where two "
                 "faces fold onto each other; the paper uses 0.1 to 1.",
         .type = ParamType::Double,
         .default_value = 0.5,
         .min = 1e-9,
         .max = 100.0},
    };
    for (auto& s : pair_param_specs()) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.edge_curvature",
         .display_name = "Edge curvature",
         .description = "Per vertex of both meshes: the paper's edge curvature (§3.2, eq. 5), the "
                        "mean over the incident edges with exactly two faces of 1 / (pi - "
                        "arccos(n1 . n2) + eta), n1 and n2 the normals of the edge's faces (flat: "
                        "1 / (pi + eta)). OTHER's values are read at the comparison pairs (paper "
                        "§3.4) and differenced. Vertices without such an edge, degenerate and "
                        "unreferenced vertices are NaN and counted under flagged.*.",
         .version = "1.0",
         .params = params(),
         .bytes_per_face = 30},
        [] { return std::unique_ptr<Metric>(new EdgeCurvatureMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

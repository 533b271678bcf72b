// SPDX-License-Identifier: MIT
// Adapter: registers metric.mean_curvature.
#include <cmath>

#include "curvature_result.h"
#include "mean_curvature.h"
#include "meshdiff/correspondence.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

std::vector<double> absolute(std::vector<double> v)
{
    for (double& x : v) {
        x = std::abs(x);
    }
    return v;
}

const curvature::FieldNaming naming{"mean_curvature", "Mean curvature", "1/length", true};

curvature::FieldNaming paper_naming()
{
    curvature::FieldNaming n = naming;
    n.title = "Mean curvature (paper scale)";
    return n;
}

class MeanCurvatureMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet& params) const override
    {
        // The tables name the normalisation, so that a reader comparing with the paper's
        // numbers (a third of the standard ones) sees which one a column holds.
        const std::string n = params.get<std::string>("normalization");
        if (n != "both") {
            return curvature::curvature_contributions(naming,
                                                      n == "paper" ? "mean (paper scale)" : "mean");
        }
        // Both scales side by side (the paper-* specs): the standard columns, then the paper's.
        MetricContributions c = curvature::curvature_contributions(naming, "mean (standard)");
        const MetricContributions paper =
            curvature::curvature_contributions(paper_naming(), "mean (paper scale)", "_paper");
        c.summary.insert(c.summary.end(), paper.summary.begin(), paper.summary.end());
        c.quality.insert(c.quality.end(), paper.quality.begin(), paper.quality.end());
        c.gui = c.quality;
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        check_mesh(cmp.base(), "BASE");
        check_mesh(cmp.other(), "OTHER");
        const std::string chosen = params.get<std::string>("normalization");
        const bool both = chosen == "both";
        const auto normalization =
            both ? curvature::Normalization::Standard : curvature::normalization_from(chosen);
        // The neighbourhoods the three curvature metrics share (built by the first of them) and
        // the comparison's cached vertex normals: the same ones every metric of the run uses.
        const auto base_nb = curvature::shared_neighbourhood(cmp, cmp.base());
        // With both, the paper's scale comes from the same pass (not divided by 3), so those
        // fields are bit for bit those of a normalization=paper run; otherwise it stays empty.
        auto curvature_of = [&](const curvature::MeshNeighbourhood& nb,
                                const std::vector<Vec3>& normals,
                                std::vector<std::uint8_t>& flags) {
            if (both) {
                return curvature::mean_curvature_both(nb, normals, cmp.threads(), &flags);
            }
            return std::pair{
                curvature::mean_curvature(nb, normalization, normals, cmp.threads(), &flags),
                std::vector<double>{}};
        };
        std::vector<std::uint8_t> base_flags, other_flags;
        const auto [base, base_paper] =
            curvature_of(*base_nb, cmp.base_vertex_normals(), base_flags);
        progress.check(0.2, "mean curvature of BASE");
        const auto other_nb = curvature::shared_neighbourhood(cmp, cmp.other());
        const auto [other, other_paper] =
            curvature_of(*other_nb, cmp.other_vertex_normals(), other_flags);
        progress.check(0.4, "mean curvature of OTHER");
        MetricResult r;
        curvature::append_paired_fields(r, cmp, params, progress, naming, base, other);
        // The unsigned view (the magnitude of eq. 4's mean curvature normal), compared the same
        // way: |H| is transferred, not |transferred H|, so the difference is ||H| - |H'||, the
        // difference of the magnitudes (not |H - H'|): named mean_curvature_magnitude_*.
        curvature::FieldNaming unsigned_naming = naming;
        unsigned_naming.metric = "mean_curvature_magnitude";
        unsigned_naming.title = "Mean curvature magnitude |H|";
        unsigned_naming.signed_values = false;
        unsigned_naming.key_prefix = "magnitude_";
        curvature::append_paired_fields(r, cmp, params, progress, unsigned_naming, absolute(base),
                                        absolute(other));
        if (both) {
            curvature::append_paired_fields(r, cmp, params, progress, paper_naming(), base_paper,
                                            other_paper, "_paper");
        }
        curvature::append_flags(r, naming,
                                curvature::CurvatureFlags::from_bits(std::move(base_flags)),
                                curvature::CurvatureFlags::from_bits(std::move(other_flags)));
        return r;
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "normalization",
         .label = "Normalization",
         .help = "standard: divide the cotangent sum of eq. 4 by 4 A/3 (A the incident triangle "
                 "area), so a sphere of radius r gives 1/r; paper: divide by 4 A as eq. 4 is "
                 "written, which gives a third of that; both: the standard fields and, under "
                 "*_paper, the paper's.",
         .type = ParamType::Choice,
         .default_value = std::string("standard"),
         .choices = {"standard", "paper", "both"}},
    };
    for (auto& s : pair_param_specs()) {
        p.push_back(std::move(s));
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_metric({.id = "metric.mean_curvature",
                  .display_name = "Mean curvature",
                  .description =
                      "Per vertex of both meshes: the cotangent formula of the mean curvature "
                      "normal (paper §3.2, eq. 4, after Desbrun et al.), |sum of (cot a + cot b)"
                      "(p_i - p_j)| / (4 A/3) with A the incident triangle area (normalization="
                      "standard: 1/r on a sphere of radius r; paper: / 4A, a third of it; both: "
                      "the two, the paper's under *_paper), signed "
                      "by the vertex normal. OTHER's values are read at the comparison pairs "
                      "(paper §3.4) and differenced; the report has the signed values and, under "
                      "*_abs, the absolute ones. Degenerate and unreferenced vertices are NaN and "
                      "counted under flagged.*.",
                  .version = "1.0",
                  .params = params(),
         .bytes_per_face = 56},
                 [] { return std::unique_ptr<Metric>(new MeanCurvatureMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

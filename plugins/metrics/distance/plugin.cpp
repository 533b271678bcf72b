// SPDX-License-Identifier: MIT
// Adapter: registers metric.distance.
#include <algorithm>

#include "distance.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

ScalarField field(std::string name, std::string label, FieldKind kind, std::vector<double> v)
{
    return {.name = std::move(name),
            .label = std::move(label),
            .location = Location::Vertex,
            .side = Side::Base,
            .kind = kind,
            .unit = "length",
            .values = std::move(v)};
}

class DistanceMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet& params) const override
    {
        MetricContributions c;
        c.summary = {{"field", "distance", "length"},
                     {"normals_opposite", "pairs with opposite normals", ""}};
        if (params.get<std::string>("mode") == "montecarlo") {
            // A sampled run says how many samples and which seed, so it can be repeated.
            c.summary.push_back({"samples", "Monte Carlo samples", "", Better::Neither});
            c.summary.push_back({"seed", "seed", "number", Better::Neither});
        }
        c.quality = {{"field.mean", "distance avg", "length"},
                     {"field.max", "distance max", "length"}};
        c.gui = {{"field.mean", "distance mean", "length"},
                 {"field.rms", "distance RMS", "length"},
                 {"field.max", "distance max", "length"},
                 {"normals_opposite", "opposite normals", ""}};
        c.plot = {{"field.mean", "mean distance", "length"}};
        c.plot_rank = 2;
        c.figures = {"distance", "signed_distance"};
        c.interactive_default = true;
        c.cached_keys = {adjacency_cache_key()};
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        const bool mc = params.get<std::string>("mode") == "montecarlo";
        distance::DistanceFields d =
            mc ? distance::montecarlo_distance(cmp, params.get<std::int64_t>("samples"), cmp.seed(),
                                               progress)
               : distance::exact_distance(cmp, normal_check_from(params), progress);
        MetricResult r;
        r.fields.push_back({field("distance", "Distance to OTHER", FieldKind::Magnitude,
                                  std::move(d.unsigned_distance)),
                            "field"});
        r.fields.push_back({field("signed_distance", "Signed distance to OTHER", FieldKind::Signed,
                                  std::move(d.signed_distance)),
                            "signed"});
        r.scalars.emplace_back("normals_opposite", static_cast<double>(d.normals_opposite));
        if (mc) {
            r.scalars.emplace_back("samples",
                                   static_cast<double>(params.get<std::int64_t>("samples")));
            r.scalars.emplace_back("seed", static_cast<double>(cmp.seed()));
        }
        return r;
    }
};

std::vector<ParamSpec> params()
{
    std::vector<ParamSpec> p = {
        {.key = "mode",
         .label = "Mode",
         .help = "exact: closest point on OTHER's triangles (paper eq. 1); montecarlo: nearest of "
                 "`samples` random points on OTHER (the paper's Monte Carlo variant, an upper "
                 "bound that converges to the exact distance).",
         .type = ParamType::Choice,
         .default_value = std::string("exact"),
         .choices = {"exact", "montecarlo"}},
        {.key = "samples",
         .label = "Samples",
         .help = "montecarlo: number of points drawn on OTHER, uniform by area, from the run's "
                 "--seed.",
         .type = ParamType::Int,
         .default_value = std::int64_t{100000},
         .min = 1.0,
         .max = 1e9,
         .unit = Unit::Count},
    };
    for (const auto& s : pair_param_specs()) {
        if (s.key == "normal_check") {
            p.push_back(s);
        }
    }
    return p;
}

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.distance",
         .display_name = "Minimum distance",
         .description = "Per BASE vertex p: e(p, S') = min over q of OTHER of |p - q| (paper §3.1, "
                        "eq. 1), the comparison pair (p, q), and the signed distance (sign of "
                        "(p - q) . n'(q)). Counts pairs whose normals face opposite ways.",
         .version = "1.0",
         .params = params(),
         .bytes_per_face = 10},
        [] { return std::unique_ptr<Metric>(new DistanceMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

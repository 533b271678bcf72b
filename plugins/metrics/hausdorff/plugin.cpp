// SPDX-License-Identifier: MIT
// Adapter: registers metric.hausdorff.
#include <string>

#include "hausdorff.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

void add_direction(MetricResult& r, const std::string& key, const hausdorff::OneSided& h)
{
    r.scalars.emplace_back(key + ".lower", h.lower);
    r.scalars.emplace_back(key + ".upper", h.upper);
    r.scalars.emplace_back(key + ".subdivisions", static_cast<double>(h.subdivisions));
    if (!h.converged) {
        r.warnings.push_back("hausdorff " + key +
                             ": stopped at the subdivision depth or memory limit; the bounds "
                             "hold but upper - lower may exceed the tolerance");
    }
}

class HausdorffMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        MetricContributions c;
        for (const char* dir : {"base_to_other", "other_to_base", "symmetric"}) {
            for (const char* bound : {"lower", "upper"}) {
                const std::string path = std::string(dir) + "." + bound;
                c.summary.push_back({path, "Hausdorff " + path, "length"});
            }
        }
        c.quality = {{"symmetric.upper", "Hausdorff (sym., upper)", "length"}};
        c.gui = {{"symmetric.lower", "Hausdorff (sym.) lower", "length"},
                 {"symmetric.upper", "Hausdorff (sym.) upper", "length"},
                 {"base_to_other.upper", "BASE to OTHER upper", "length"},
                 {"other_to_base.upper", "OTHER to BASE upper", "length"}};
        c.plot = {{"symmetric.upper", "symmetric Hausdorff distance (upper bound)", "length"}};
        c.plot_rank = 1;
        // Its subdivision queues and the other side's light index (measured with heaptrack on
        // a 1M + 100k pair): the largest temporaries of any metric.
        c.temporary_bytes_per_face = 55;
        // Both meshes' adjacencies come from the comparison's cache (shared with distance and
        // the curvature metrics).
        c.cached_keys = {adjacency_cache_key()};
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        hausdorff::Result h = hausdorff::compute(cmp, params.get<double>("tolerance"), progress);
        MetricResult r;
        add_direction(r, "base_to_other", h.base_to_other);
        add_direction(r, "other_to_base", h.other_to_base);
        r.scalars.emplace_back("symmetric.lower", h.symmetric_lower);
        r.scalars.emplace_back("symmetric.upper", h.symmetric_upper);
        r.scalars.emplace_back("tolerance", h.tolerance);
        // Per BASE face, so a user sees where the maximum can be; no Stats (report_key "").
        r.fields.push_back({{.name = "hausdorff_face_upper",
                             .label = "Upper bound of the distance to OTHER over the face",
                             .location = Location::Face,
                             .side = Side::Base,
                             .kind = FieldKind::Magnitude,
                             .unit = "length",
                             .values = std::move(h.base_to_other.face_upper)},
                            ""});
        return r;
    }
};

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.hausdorff",
         .display_name = "Hausdorff distance",
         .description =
             "Bounded-error Hausdorff distance over the whole surface, not only the vertices: "
             "one-sided h(S, S') = max over points p of BASE of d(p, S'), the reverse h(S', S) "
             "and the symmetric maximum, each as a proven [lower, upper] with upper - lower <= "
             "tolerance. Best-first triangle subdivision with the convexity bound of Tang et "
             "al., 'Interactive Hausdorff distance computation for general polygonal models', "
             "SIGGRAPH 2009, and a projection bound (the height of OTHER over a triangle's "
             "plane) for coarse triangles over fine surfaces. Also the field "
             "hausdorff_face_upper: an upper bound of the distance over each BASE face.",
         .version = "1.0",
         .params = {{.key = "tolerance",
                     .label = "Tolerance",
                     .help = "Largest allowed upper - lower, as a fraction of BASE's bounding-box "
                             "diagonal (1e-4 = 0.01%). Smaller costs more subdivision.",
                     .type = ParamType::Double,
                     .default_value = 1e-4,
                     .min = 1e-9,
                     .max = 1.0,
                     .unit = Unit::RelativeToDiagonal}},
         .bytes_per_face = 52},
        [] { return std::unique_ptr<Metric>(new HausdorffMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

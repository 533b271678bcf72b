// SPDX-License-Identifier: MIT
// Adapter: registers metric.area_volume.
#include "area_volume.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class AreaVolumeMetric final : public Metric
{
public:
    //! Paper Table 2 (area and both volumes with their change), the changes in the console and
    //! the GUI, and the three values of each mesh in its MeshSummary.
    MetricContributions contributions(const ParamSet&) const override
    {
        MetricContributions c;
        c.measures = {{"area", "area", "length^2"},
                      {"volume", "volume", "length^3"},
                      {"volume_paper", "volume (eq. 6)", "length^3"}};
        for (const auto& m : c.measures) {
            c.summary.push_back({m.key + ".change_pct", m.label + " change", "%", Better::Neither});
        }
        c.gui = c.summary;
        c.mesh_summary = {{"area"}, {"volume"}, {"volume_paper"}};
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet&, Progress& progress) const override
    {
        const auto b = area_volume::measure(cmp.base());
        progress.check(0.5, "area and volume");
        const auto o = &cmp.base() == &cmp.other() ? b : area_volume::measure(cmp.other());
        progress.check(1.0, "area and volume");
        MetricResult r;
        auto change = [&](const std::string& key, double x, double y) {
            r.scalars.emplace_back(key + ".base", x);
            r.scalars.emplace_back(key + ".other", y);
            r.scalars.emplace_back(key + ".change_pct", area_volume::change_pct(x, y));
        };
        change("area", b.area, o.area);
        change("volume", b.volume, o.volume);
        change("volume_paper", b.volume_paper, o.volume_paper);
        return r;
    }
};

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.area_volume",
         .display_name = "Area and volume",
         .description = "Surface area, signed volume by the divergence theorem (exact for closed "
                        "meshes) and the paper's volume estimate (§3.3, eq. 6, about the mean of "
                        "the vertices) of both meshes, with the change in percent (Table 2).",
         .version = "1.0",
         .bytes_per_face = 4},
        [] { return std::unique_ptr<Metric>(new AreaVolumeMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

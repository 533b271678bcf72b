// SPDX-License-Identifier: MIT
// Adapter: registers metric.msdm2. Uses core's public headers only (meshdiff/...), as a plugin
// written out of tree would.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "meshdiff/comparison.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/plugin.h"
#include "msdm2.h"

namespace {

using namespace meshdiff;

bool both_directions(const ParamSet& params)
{
    return params.get<std::string>("direction") == "both";
}

msdm2::Settings settings_from(const ParamSet& params)
{
    msdm2::Settings s;
    s.scales = static_cast<int>(params.get<std::int64_t>("scales"));
    s.base_radius = params.get<double>("base_radius");
    s.radius_step = params.get<double>("radius_step");
    s.window_factor = params.get<double>("window_factor");
    s.pooling_exponent = params.get<double>("pooling_exponent");
    return s;
}

// What a run with both directions leaves for the reverse run of `--both-directions` (OTHER as
// BASE): its pivot's local map and the two global values, so that the second run reads the
// first's passes instead of computing them again (issue 22). Taken once, then empty.
struct Handoff
{
    mutable std::mutex mutex;
    mutable std::optional<msdm2::Result> result;
};

std::string handoff_key(const ParamSet& params)
{
    std::string key = "metric.msdm2.handoff";
    for (const auto& [k, v] : params.values()) {
        key += ";" + k + "=" + format_param(v);
    }
    return key;
}

// Boundary, non-manifold and unreferenced counts of one mesh (core's marks), as the curvature
// metrics report theirs: those vertices get a value, except the unreferenced ones (NaN).
void add_counts(MetricResult& r, const std::string& prefix, const MeshAdjacency& adjacency)
{
    std::size_t boundary = 0, non_manifold = 0, unreferenced = 0;
    const auto marks = adjacency.vertex_marks();
    for (std::size_t v = 0; v < marks.size(); ++v) {
        boundary += (marks[v] & static_cast<std::uint8_t>(VertexMark::Boundary)) != 0;
        non_manifold += (marks[v] & static_cast<std::uint8_t>(VertexMark::NonManifold)) != 0;
        unreferenced += adjacency.faces_of(v).empty();
    }
    r.scalars.emplace_back(prefix + "boundary", static_cast<double>(boundary));
    r.scalars.emplace_back(prefix + "non_manifold", static_cast<double>(non_manifold));
    r.scalars.emplace_back(prefix + "unreferenced", static_cast<double>(unreferenced));
}

class Msdm2Metric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet& params) const override
    {
        MetricContributions c;
        const bool both = both_directions(params);
        // The symmetric value is the headline where both directions ran; otherwise BASE's.
        const std::string main = both ? "symmetric" : "base_to_other";
        c.summary = {{"field", "MSDM2 local map on BASE", "", Better::Lower}};
        if (both) {
            c.summary.push_back({"symmetric", "MSDM2 symmetric", "", Better::Lower});
            c.summary.push_back({"base_to_other", "MSDM2 BASE to OTHER", "", Better::Lower});
            c.summary.push_back({"other_to_base", "MSDM2 OTHER to BASE", "", Better::Lower});
        } else {
            c.summary.push_back({"base_to_other", "MSDM2 BASE to OTHER", "", Better::Lower});
        }
        c.quality = {{main, both ? "MSDM2 (sym.)" : "MSDM2", "", Better::Lower}};
        c.gui = c.summary;
        c.gui.erase(c.gui.begin());
        c.gui.push_back({"field.max", "MSDM2 local max", "", Better::Lower});
        c.plot = {{main, both ? "MSDM2 (symmetric)" : "MSDM2 (BASE to OTHER)", "", Better::Lower}};
        c.plot_rank = 50;
        c.figures = {"msdm2"};
        c.cached_keys = {adjacency_cache_key()};
        // Beyond the shared pairs and adjacencies: both edge graphs (about 13 bytes per face
        // each), the matches of both directions (14), OTHER's closest-point tree while its
        // matches are made (about 19), the per-scale curvatures and the local map (about 10);
        // 37 MB on the 269k + 269k-face igea pair.
        c.temporary_bytes_per_face = 70;
        // About 1.8 s for a 269k + 269k-face pair on 2 cores, more than every other metric
        // together: it runs when named (--metrics msdm2), not in every compare.
        c.run_by_default = false;
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet& params,
                         Progress& progress) const override
    {
        check_mesh(cmp.base(), "BASE");
        check_mesh(cmp.other(), "OTHER");
        const bool both = both_directions(params);
        msdm2::Result m;
        const std::string key = handoff_key(params);
        auto handoff = [&](const TriangleMesh& pivot) {
            return cmp.cached<Handoff>(pivot, key, [] { return std::make_shared<Handoff>(); });
        };
        std::optional<msdm2::Result> earlier;
        if (both) {
            const auto mine = handoff(cmp.base());
            const std::lock_guard lock(mine->mutex);
            earlier.swap(mine->result);
        }
        if (earlier) {
            m = std::move(*earlier);
            progress.check(1.0, "MSDM2 (from the forward run)");
        } else {
            m = msdm2::compute(cmp, settings_from(params), both, progress);
            if (both && m.other_to_base) {
                // The reverse run's BASE-to-OTHER is this run's OTHER-to-BASE: hand it over with
                // its map (moved: this run reports only BASE's map).
                msdm2::Result swapped;
                swapped.base_to_other = std::move(*m.other_to_base);
                swapped.other_to_base =
                    msdm2::Direction{{}, m.base_to_other.global, m.base_to_other.undefined};
                swapped.symmetric = m.symmetric;
                m.other_to_base = msdm2::Direction{
                    {}, swapped.base_to_other.global, swapped.base_to_other.undefined};
                const auto theirs = handoff(cmp.other());
                const std::lock_guard lock(theirs->mutex);
                theirs->result = std::move(swapped);
            }
        }
        MetricResult r;
        r.scalars.emplace_back("base_to_other", m.base_to_other.global);
        if (m.other_to_base) {
            r.scalars.emplace_back("other_to_base", m.other_to_base->global);
            r.scalars.emplace_back("symmetric", m.symmetric);
        }
        add_counts(r, "flagged.", *shared_adjacency(cmp, cmp.base()));
        add_counts(r, "flagged_other.", *shared_adjacency(cmp, cmp.other()));
        if (m.base_to_other.undefined > 0) {
            r.warnings.push_back("msdm2: " + std::to_string(m.base_to_other.undefined) +
                                 " unreferenced vertices of BASE have no local value; they are "
                                 "NaN, counted as nonfinite and left out of the pooling");
        }
        if (m.other_to_base && m.other_to_base->undefined > 0) {
            r.warnings.push_back("msdm2: " + std::to_string(m.other_to_base->undefined) +
                                 " unreferenced vertices of OTHER are left out of the pooling of "
                                 "other_to_base");
        }
        r.fields.push_back({{.name = "msdm2",
                             .label = "MSDM2 local distortion of BASE against OTHER",
                             .location = Location::Vertex,
                             .side = Side::Base,
                             .kind = FieldKind::Magnitude,
                             .unit = "",
                             .values = std::move(m.base_to_other.local)},
                            "field"});
        return r;
    }
};

std::vector<ParamSpec> params()
{
    return {
        {.key = "scales",
         .label = "Scales",
         .help = "Number of neighbourhood scales averaged into each local value (the paper and "
                 "the reference: 3).",
         .type = ParamType::Int,
         .default_value = std::int64_t{3},
         .min = 1.0,
         .max = 100.0,
         .unit = Unit::Count},
        {.key = "base_radius",
         .label = "Base radius",
         .help = "Curvature radius of the first scale, as a fraction of the largest side of the "
                 "pivot mesh's bounding box (BASE for base_to_other); the window is "
                 "window_factor times it.",
         .type = ParamType::Double,
         .default_value = 0.002,
         .min = 1e-6,
         .max = 1.0},
        {.key = "radius_step",
         .label = "Radius step",
         .help = "Added to the curvature radius at each further scale, as a fraction of the "
                 "largest side of the pivot's bounding box (default: 0.002, 0.003, 0.004).",
         .type = ParamType::Double,
         .default_value = 0.001,
         .min = 0.0,
         .max = 1.0},
        {.key = "window_factor",
         .label = "Window factor",
         .help = "Radius of the local statistics window over the curvature radius of its scale "
                 "(the reference: 5); the Gaussian weights have a standard deviation of half "
                 "the window radius.",
         .type = ParamType::Double,
         .default_value = 5.0,
         .min = 0.1,
         .max = 100.0,
         .advanced = true},
        {.key = "pooling_exponent",
         .label = "Pooling exponent",
         .help = "Minkowski exponent of the pooling of the local values into the global value "
                 "(the paper: 3).",
         .type = ParamType::Double,
         .default_value = 3.0,
         .min = 0.1,
         .max = 100.0},
        {.key = "direction",
         .label = "Direction",
         .help = "both: base_to_other (BASE as the pivot), other_to_base (OTHER as the pivot) "
                 "and symmetric, their mean; base_to_other: BASE as the pivot only (half the "
                 "work).",
         .type = ParamType::Choice,
         .default_value = std::string("both"),
         .choices = {"both", "base_to_other"}},
    };
}

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.msdm2",
         .display_name = "MSDM2 perceptual distortion",
         .description =
             "MSDM2 (G. Lavoue, 'A Multiscale Metric for 3D Mesh Visual Quality Assessment', "
             "Computer Graphics Forum 30(5), 2011), as the author's reference implementation "
             "(MEPP2) computes it: mean curvature from the normal-cycle tensor over balls of "
             "three radii, OTHER's curvature read at each vertex's closest point, Gaussian-"
             "weighted curvature mean, contrast and structure differences over windows of five "
             "times the radius, averaged over the scales and pooled with exponent 3. Field "
             "msdm2: the local distortion of BASE against OTHER (0: identical; mostly below 1, the "
             "structure term passes 1 where the curvatures are anti-correlated); "
             "scalars base_to_other, other_to_base and symmetric (their mean). Unreferenced "
             "vertices are NaN.",
         .version = "1.0",
         .params = params(),
         .bytes_per_face = 110},
        [] { return std::unique_ptr<Metric>(new Msdm2Metric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

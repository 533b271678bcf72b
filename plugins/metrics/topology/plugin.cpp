// SPDX-License-Identifier: MIT
// Adapter: registers metric.topology.
#include "meshdiff/plugin.h"
#include "topology.h"

namespace {

using namespace meshdiff;

void add_counts(MetricResult& r, const std::string& side, const topology::TopologyCounts& t)
{
    const std::pair<const char*, double> rows[] = {
        {"vertices", double(t.vertices)},
        {"faces", double(t.faces)},
        {"edges", double(t.edges)},
        {"components", double(t.components)},
        {"boundary_edges", double(t.boundary_edges)},
        {"boundary_loops", double(t.boundary_loops)},
        {"euler_characteristic", double(t.euler_characteristic)},
        {"genus", double(t.genus)},
        {"closed_components", double(t.closed_components)},
        {"non_manifold_edges", double(t.non_manifold_edges)},
        {"non_manifold_vertices", double(t.non_manifold_vertices)},
        {"degenerate_faces", double(t.degenerate_faces)},
        {"unreferenced_vertices", double(t.unreferenced_vertices)},
        {"inconsistent_edges", double(t.inconsistent_edges)},
    };
    for (const auto& [k, v] : rows) {
        r.scalars.emplace_back(side + "." + k, v);
    }
}

//! The counts of a MeshSummary (DESIGN §4), in its order; vertices and faces come from core.
const char* const summary_counts[] = {"edges",
                                      "components",
                                      "boundary_edges",
                                      "boundary_loops",
                                      "euler_characteristic",
                                      "genus",
                                      "closed_components",
                                      "non_manifold_edges",
                                      "non_manifold_vertices",
                                      "degenerate_faces",
                                      "unreferenced_vertices",
                                      "inconsistent_edges"};

class TopologyMetric final : public Metric
{
public:
    MetricContributions contributions(const ParamSet&) const override
    {
        MetricContributions c;
        for (const char* key : summary_counts) {
            c.mesh_summary.push_back({key, true});
        }
        for (const char* side : {"base", "other"}) {
            for (const char* key :
                 {"components", "genus", "boundary_loops", "non_manifold_edges"}) {
                c.summary.push_back(
                    {std::string(side) + "." + key,
                     std::string(side == std::string("base") ? "BASE " : "OTHER ") + key, "",
                     Better::Neither});
            }
        }
        c.gui = c.summary;
        return c;
    }

    MetricResult compute(const Comparison& cmp, const ParamSet&, Progress& progress) const override
    {
        MetricResult r;
        const auto base = topology::count_topology(cmp.base(), cmp.threads());
        progress.check(0.5, "topology");
        add_counts(r, "base", base);
        // A mesh against itself (`info`, summaries) is counted once.
        add_counts(r, "other",
                   &cmp.base() == &cmp.other()
                       ? base
                       : topology::count_topology(cmp.other(), cmp.threads()));
        progress.check(1.0, "topology");
        return r;
    }
};

void register_components(Registrar& r)
{
    r.add_metric(
        {.id = "metric.topology",
         .display_name = "Topology",
         .description = "Counts of both meshes: vertices, faces, edges, connected components, "
                        "boundary loops, Euler characteristic, genus of the closed components, "
                        "non-manifold edges and vertices, degenerate faces, unreferenced vertices.",
         .version = "1.0",
         .bytes_per_face = 10},
        [] { return std::unique_ptr<Metric>(new TopologyMetric); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

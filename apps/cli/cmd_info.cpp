// SPDX-License-Identifier: MIT
// `meshdiff info MESH [--json]`: the MeshSummary of one mesh.
#include "meshdiff/engine/summary.h"
#include "meshdiff/mesh_io.h"
#include "command.h"

namespace meshdiff::cli {

Command info_command()
{
    return {.name = "info",
            .synopsis = "info MESH [--json]",
            .summary = "counts, topology, area and volume of one mesh (file or gen: URI)",
            .examples =
                "  meshdiff info ../shared/data/bun_zipper.ply\n"
                "  meshdiff info 'gen:torus?major=2&minor=0.5' --json\n",
            .n_args = 1,
            .args_text = "one MESH",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("json", po::bool_switch(), "machine-readable output");
                },
            .kinds =
                [](const Invocation&) {
                    return std::vector{ComponentKind::Reader, ComponentKind::Writer,
                                       ComponentKind::Metric};
                },
            .run =
                [](Registry& reg, const Invocation& in, std::ostream& out) {
                    Progress progress = make_progress(in);
                    const TriangleMesh mesh =
                        load_mesh(reg, in.args[0], in.overrides, progress, in.threads);
                    const auto s = engine::mesh_summary(reg, mesh, in.args[0], true, nullptr,
                                                        "base", progress);
                    progress.report(1.0, "");
                    out << (in.vm["json"].as<bool>() ? engine::to_json(s).dump(2) + "\n"
                                                     : engine::format_summary(s));
                    return 0;
                }};
}

}  // namespace meshdiff::cli

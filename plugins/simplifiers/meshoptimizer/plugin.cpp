// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.meshoptimizer.
#include "meshdiff/plugin.h"
#include "meshopt_simplifier.h"

namespace {

using namespace meshdiff;

class MeshoptSimplifier final : public Simplifier
{
public:
    // A max error bounds the method's own estimate (meshoptimizer's relative error times the mesh
    // extent), not a distance.
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.max_error = TargetSupport::ErrorBound::Reported};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        meshopt::Settings s;
        s.mode = params.get<std::string>("mode") == "sloppy" ? meshopt::Mode::Sloppy
                                                             : meshopt::Mode::Simplify;
        s.target_error = params.get<double>("target_error");
        s.lock_border = params.get<bool>("lock_border");
        return meshopt::simplify(input, target, s, progress);
    }
};

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.meshoptimizer",
         .display_name = "meshoptimizer",
         .description =
             "meshoptimizer 0.18 as an HMR method (paper §2.1): meshopt_simplify (quadric edge "
             "collapses that keep the topology and only select input vertices) or "
             "meshopt_simplifySloppy (grid vertex clustering). The reported error is "
             "meshoptimizer's relative error times meshopt_simplifyScale, in mesh units.",
         .version = "1.0",
         .params = {{.key = "mode",
                     .label = "Mode",
                     .help = "simplify: meshopt_simplify, topology-preserving edge collapses that "
                             "may stop before the target; sloppy: meshopt_simplifySloppy, grid "
                             "clustering that ignores topology and usually reaches it.",
                     .type = ParamType::Choice,
                     .default_value = std::string("simplify"),
                     .choices = {"simplify", "sloppy"}},
                    {.key = "target_error",
                     .label = "Target error",
                     .help = "With a face or ratio target: the largest error meshoptimizer may "
                             "introduce, relative to the mesh extent (meshopt_simplifyScale); 1 "
                             "means no limit. A max-error target replaces it.",
                     .type = ParamType::Double,
                     .default_value = 1.0,
                     .min = 0.0,
                     .max = 1.0},
                    {.key = "lock_border",
                     .label = "Lock border",
                     .help = "simplify mode: vertices on boundary edges never move "
                             "(meshopt_SimplifyLockBorder).",
                     .type = ParamType::Bool,
                     .default_value = false}},
         .bytes_per_face = 137},
        [] { return std::unique_ptr<Simplifier>(new MeshoptSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

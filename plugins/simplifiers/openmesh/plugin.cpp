// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.openmesh.
#include "meshdiff/plugin.h"
#include "openmesh_decimater.h"

namespace {

using namespace meshdiff;

class OpenMeshSimplifier final : public Simplifier
{
public:
    // A max error bounds the method's own estimate (the quadric module's RMS error times the
    // diagonal), not a distance.
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.max_error = TargetSupport::ErrorBound::Reported};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        openmesh_decimater::Settings s;
        s.max_normal_deviation_deg = params.get<double>("max_normal_deviation");
        s.hausdorff = params.get<bool>("hausdorff");
        s.hausdorff_tolerance = params.get<double>("hausdorff_tolerance");
        s.aspect_ratio = params.get<bool>("aspect_ratio");
        s.min_aspect_ratio = params.get<double>("min_aspect_ratio");
        s.edge_length = params.get<bool>("edge_length");
        s.max_edge_length = params.get<double>("max_edge_length");
        return openmesh_decimater::simplify(input, target, s, progress);
    }
};

std::vector<ParamSpec> params()
{
    return {
        {.key = "max_normal_deviation",
         .label = "Max normal deviation",
         .help = "ModNormalFlipping: largest angle a face normal may turn in one collapse; 90 "
                 "(OpenMesh's default) only forbids flipped faces.",
         .type = ParamType::Double,
         .default_value = 90.0,
         .min = 0.0,
         .max = 180.0,
         .unit = Unit::Degrees},
        {.key = "hausdorff",
         .label = "Hausdorff module",
         .help = "Adds ModHausdorff: a collapse must keep the input vertices assigned to the "
                 "changed faces within hausdorff_tolerance of them.",
         .type = ParamType::Bool,
         .default_value = false},
        {.key = "hausdorff_tolerance",
         .label = "Hausdorff tolerance",
         .help = "ModHausdorff's tolerance in mesh units (used when hausdorff is on).",
         .type = ParamType::Double,
         .default_value = 0.01,
         .min = 0.0,
         .max = 1e12,
         .unit = Unit::Length},
        {.key = "aspect_ratio",
         .label = "Aspect ratio module",
         .help = "Adds ModAspectRatio: a collapse may not create a face with an aspect ratio "
                 "worse than min_aspect_ratio (unless the ring was already worse).",
         .type = ParamType::Bool,
         .default_value = false},
        {.key = "min_aspect_ratio",
         .label = "Min aspect ratio",
         .help = "ModAspectRatio's limit (OpenMesh's measure, 1 = equilateral; OpenMesh's default "
                 "5). Used when aspect_ratio is on.",
         .type = ParamType::Double,
         .default_value = 5.0,
         .min = 1.0,
         .max = 1e6},
        {.key = "edge_length",
         .label = "Edge length module",
         .help = "Adds ModEdgeLength: only edges not longer than max_edge_length are collapsed.",
         .type = ParamType::Bool,
         .default_value = false},
        {.key = "max_edge_length",
         .label = "Max edge length",
         .help = "ModEdgeLength's limit in mesh units (used when edge_length is on).",
         .type = ParamType::Double,
         .default_value = 1.0,
         .min = 0.0,
         .max = 1e12,
         .unit = Unit::Length},
    };
}

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.openmesh",
         .display_name = "OpenMesh Decimater",
         .description =
             "OpenMesh 9's Decimater as an HMR method (paper §2.1): halfedge collapses ordered by "
             "ModQuadric (Garland-Heckbert area-weighted plane quadrics), with ModNormalFlipping "
             "and optional ModHausdorff, ModAspectRatio and ModEdgeLength. Vertices never move. "
             "The reported error is the largest area-weighted RMS distance of a kept vertex to "
             "the planes of the input faces it stands for, sqrt(Q / W), in mesh units; a "
             "max-error target bounds that value.",
         .version = "1.0",
         .params = params(),
         .bytes_per_face = 176},
        [] { return std::unique_ptr<Simplifier>(new OpenMeshSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

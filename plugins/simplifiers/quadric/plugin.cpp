// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.quadric.
#include "meshdiff/plugin.h"
#include "quadric.h"

namespace {

using namespace meshdiff;

quadric::Placement placement_from(const std::string& name)
{
    if (name == "memoryless")
        return quadric::Placement::Memoryless;
    if (name == "endpoints")
        return quadric::Placement::Endpoints;
    return quadric::Placement::Optimal;
}

class QuadricSimplifier final : public Simplifier
{
public:
    // A max error bounds the method's own estimate (the quadric error of the collapses), not a
    // distance.
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.max_error = TargetSupport::ErrorBound::Reported};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        quadric::Settings s;
        s.placement = placement_from(params.get<std::string>("placement"));
        s.schedule = params.get<std::string>("schedule") == "heap" ? quadric::Schedule::Heap
                                                                   : quadric::Schedule::Passes;
        s.area_weighted = params.get<bool>("area_weighted");
        s.boundary_weight = params.get<double>("boundary_weight");
        s.preserve_boundary = params.get<bool>("preserve_boundary");
        s.max_normal_change_deg = params.get<double>("max_normal_change_deg");
        s.min_triangle_quality = params.get<double>("min_triangle_quality");
        return quadric::simplify(input, target, s, progress);
    }
};

std::vector<ParamSpec> params()
{
    return {
        {.key = "placement",
         .label = "Placement",
         .help = "optimal: the point minimising the summed quadric (Garland-Heckbert), falling "
                 "back to the best of the endpoints and the midpoint when the system is "
                 "ill-conditioned; memoryless: the same with quadrics rebuilt from the current "
                 "faces after each collapse (Lindstrom-Turk 1998 idea); endpoints: the better "
                 "endpoint, so output vertices are input vertices.",
         .type = ParamType::Choice,
         .default_value = std::string("optimal"),
         .choices = {"optimal", "memoryless", "endpoints"}},
        {.key = "schedule",
         .label = "Schedule",
         .help =
             "passes: each pass sorts every edge's collapse by cost and does them in that "
             "order, skipping edges next to a collapse of the pass, then repeats (fast, "
             "after meshoptimizer); heap: always the cheapest collapse next (Garland-Heckbert's "
             "strict order, about 3x slower, somewhat smaller error).",
         .type = ParamType::Choice,
         .default_value = std::string("passes"),
         .choices = {"passes", "heap"}},
        {.key = "area_weighted",
         .label = "Area-weighted quadrics",
         .help = "Weight each face plane by the face's area, so small faces do not count as much "
                 "as large ones; off weights every plane by 1.",
         .type = ParamType::Bool,
         .default_value = true},
        {.key = "boundary_weight",
         .label = "Boundary weight",
         .help = "Weight of the plane through each boundary edge perpendicular to its face, "
                 "times the squared edge length when area-weighted; larger keeps open borders "
                 "more exactly, 0 leaves them unconstrained.",
         .type = ParamType::Double,
         .default_value = 100.0,
         .min = 0.0,
         .max = 1e9},
        {.key = "preserve_boundary",
         .label = "Preserve boundary",
         .help = "Never move or remove a boundary vertex (open borders stay exactly as they are).",
         .type = ParamType::Bool,
         .default_value = false},
        {.key = "max_normal_change_deg",
         .label = "Max normal change",
         .help = "Reject a collapse that turns a surviving face's normal by more than this, "
                 "against its normal before the collapse and against its input face's normal; "
                 "90 only prevents flipped faces, smaller keeps the surface smoother.",
         .type = ParamType::Double,
         .default_value = 60.0,
         .min = 1.0,
         .max = 180.0,
         .unit = Unit::Degrees},
        {.key = "min_triangle_quality",
         .label = "Min triangle quality",
         .help = "Reject a collapse that makes a triangle of quality 4*sqrt(3)*area / (sum of "
                 "squared edges) below this (1 equilateral, 0 degenerate), unless the face was "
                 "already worse.",
         .type = ParamType::Double,
         .default_value = 0.001,
         .min = 0.0,
         .max = 0.9,
         .advanced = true},
    };
}

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.quadric",
         .display_name = "Quadric edge collapse (Garland-Heckbert)",
         .description =
             "Edge collapse by the quadric error metric of Garland & Heckbert 1997 "
             "(area-weighted face planes, boundary constraint planes, optimal placement), in "
             "batched passes of cost-sorted collapses (after meshoptimizer) or in strict heap "
             "order, with "
             "link-condition, fold-over and needle checks, so a closed manifold stays closed, "
             "manifold and of the same genus. Non-manifold vertices are locked. reported_error "
             "is the largest sqrt(Q(p)/W) of the accepted collapses, in mesh units: the "
             "weighted RMS distance from the placed vertex to the input planes merged into it "
             "(an estimate, not a Hausdorff bound). vertex_origin is the surviving input vertex "
             "of each collapse chain.",
         .version = "1.3",
         .params = params(),
         .bytes_per_face = 155},
        [] { return std::unique_ptr<Simplifier>(new QuadricSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

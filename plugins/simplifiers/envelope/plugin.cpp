// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.envelope.
#include <cstdint>
#include <memory>
#include <string>

#include "envelope.h"
#include "meshdiff/errors.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class EnvelopeSimplifier final : public Simplifier
{
public:
    // Its two-sided bound holds for every point of both surfaces, so for their vertices.
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.max_error = TargetSupport::ErrorBound::VertexDistance};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        envelope::Settings s;
        if (target.kind == SimplifyTarget::Kind::MaxError) {
            // A MaxError target is the bound itself (already in mesh units).
            s.epsilon = target.value;
        } else {
            s.epsilon = params.get<double>("epsilon") * bounding_box(input).diagonal();
            s.target_faces = target.faces_for(input.n_faces());
        }
        if (!(s.epsilon > 0))
            throw ParamError(
                "epsilon: the bound is 0 (a zero target or a flat, empty bounding "
                "box); give a positive error");
        s.max_subdivision = static_cast<int>(params.get<std::int64_t>("max_subdivision"));
        s.max_normal_change_deg = params.get<double>("max_normal_change_deg");
        return envelope::simplify(input, s, progress);
    }
};

std::vector<ParamSpec> params()
{
    return {
        {.key = "epsilon",
         .label = "Bound ε",
         .help = "The guaranteed two-sided Hausdorff bound between input and output, as a "
                 "fraction of the input's bounding-box diagonal, for --faces and --ratio "
                 "targets. A --max-error target sets the bound directly (mesh units) and "
                 "overrides this.",
         .type = ParamType::Double,
         .default_value = 0.005,
         .min = 1e-9,
         .max = 1.0,
         .unit = Unit::RelativeToDiagonal},
        {.key = "max_subdivision",
         .label = "Subdivision levels",
         .help = "How many times a triangle may be split in four while proving a bound; more "
                 "accepts more collapses near ε and costs more time.",
         .type = ParamType::Int,
         .default_value = std::int64_t{4},
         .min = 0.0,
         .max = 8.0,
         .unit = Unit::Count,
         .advanced = true},
        {.key = "max_normal_change_deg",
         .label = "Largest normal change",
         .help = "A collapse may turn no face's normal by more than this; keeps faces from "
                 "folding over inside the envelope.",
         .type = ParamType::Double,
         .default_value = 60.0,
         .min = 1.0,
         .max = 89.0,
         .unit = Unit::Degrees,
         .advanced = true},
    };
}

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.envelope",
         .display_name = "Simplification envelopes",
         .description =
             "Edge-collapse decimation inside a proven ε-envelope, after Cohen et al. 1996 "
             "(Simplification Envelopes): each collapse is accepted only if every new triangle "
             "stays within ε of the input surface and every affected part of the input stays "
             "within ε of the new triangles (convexity and projection bounds, not estimates). "
             "Output vertices are input vertices. The reported error is the guaranteed bound "
             "on both one-sided Hausdorff distances.",
         .version = "1.2",
         .params = params(),
         .bytes_per_face = 316},
        [] { return std::unique_ptr<Simplifier>(new EnvelopeSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

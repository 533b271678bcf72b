// SPDX-License-Identifier: MIT
// Adapter: registers simplifier.jade.
#include <memory>

#include "jade.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class JadeSimplifier final : public Simplifier
{
public:
    // reported_error bounds the distance of every input vertex to the output, whose vertices
    // are input vertices (jade.h).
    TargetSupport target_support(const ParamSet&) const override
    {
        return {.max_error = TargetSupport::ErrorBound::VertexDistance};
    }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet& params, Progress& progress) const override
    {
        jade::Settings s;
        if (target.kind == SimplifyTarget::Kind::MaxError)
            s.max_error = target.value;
        else
            s.target_faces = target.faces_for(input.n_faces());
        s.max_normal_change_deg = params.get<double>("max_normal_change_deg");
        s.eager_updates = params.get<std::string>("updates") == "eager";
        return jade::simplify(input, s, progress);
    }
};

void register_components(Registrar& r)
{
    r.add_simplifier(
        {.id = "simplifier.jade",
         .display_name = "Jade (global error decimation)",
         .description =
             "Vertex decimation with global error management after Ciampalini et al. 1997 "
             "(Multiresolution decimation based on global error): each removed vertex's hole "
             "is retriangulated by the fan of least error, and the next vertex removed is the "
             "one whose removal raises the tracked distance of the removed input vertices to "
             "the current faces the least. The reported error bounds the distance of every "
             "input vertex to the output. Output vertices are input vertices.",
         .version = "1.1",
         .params = {{.key = "max_normal_change_deg",
                     .label = "Largest normal change",
                     .help = "A removal may turn no face's normal by more than this; keeps "
                             "the retriangulation from folding faces over.",
                     .type = ParamType::Double,
                     .default_value = 60.0,
                     .min = 1.0,
                     .max = 89.0,
                     .unit = Unit::Degrees,
                     .advanced = true},
                    {.key = "updates",
                     .label = "Updates",
                     .help = "lazy: a removal's neighbours get their new errors when each "
                             "reaches the top of the queue (fast); eager: at once, so the next "
                             "removal is always the least error, Jade's strict order (about "
                             "1.5x slower, slightly smaller errors on small meshes). The "
                             "reported error is exact either way.",
                     .type = ParamType::Choice,
                     .default_value = std::string("lazy"),
                     .choices = {"lazy", "eager"}}},
         .bytes_per_face = 197},
        [] { return std::unique_ptr<Simplifier>(new JadeSimplifier); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

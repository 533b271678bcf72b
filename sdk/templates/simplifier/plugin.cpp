// Adapter: declares template_kind.template_name and registers it.
#include <meshdiff/plugin.h>

#include "template_name.h"

namespace {

using namespace meshdiff;

class TemplateName final : public Simplifier
{
public:
    // Face and ratio targets within 5 %; no max-error target (the engine refuses it).
    TargetSupport target_support(const ParamSet&) const override { return {}; }

    SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                            const ParamSet&, Progress& progress) const override
    {
        return template_name::simplify(input, target.faces_for(input.n_faces()), progress);
    }
};

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(TemplateName,
                          {.id = "simplifier.template_name",
                           .display_name = "Template Title",
                           .description = "Shortest edge first, collapsed to its midpoint "
                                          "(a template: replace it).",
                           .version = "0.1"})

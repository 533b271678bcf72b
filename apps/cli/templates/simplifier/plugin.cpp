// Adapter: declares @kind@.@name@ and registers it.
#include <meshdiff/plugin.h>

#include "@name@.h"

namespace {

using namespace meshdiff;

class @Name @final : public Simplifier{
    public :
        // Face and ratio targets within 5 %; no max-error target (the engine refuses it).
        TargetSupport target_support(const ParamSet&) const override{return {};
}  // namespace

SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target, const ParamSet&,
                        Progress& progress) const override
{
    return @name @ ::simplify(input, target.faces_for(input.n_faces()), progress);
}
}
;

}  // namespace

MESHDIFF_PLUGIN_COMPONENT(@Name @, {.id = "simplifier.@name@",
                                    .display_name = "@title@",
                                    .description = "Shortest edge first, collapsed to its midpoint "
                                                   "(a template: replace it).",
                                    .version = "0.1"})

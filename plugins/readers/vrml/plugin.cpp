// SPDX-License-Identifier: MIT
// Adapter: registers reader.vrml.
#include "meshdiff/plugin.h"
#include "vrml_reader.h"

namespace {

using namespace meshdiff;

class VrmlReader final : public Reader
{
public:
    //! Text: the head's own parse (a `.gz` bomb or a file of another format stops there).
    void check_head(const ReadInput& head, std::uint64_t, const ParamSet& params) const override
    {
        check_head_by_parsing(*this, head, params);
    }
    TriangleMesh read(const ReadInput& input, const ParamSet& params,
                      Progress& progress) const override
    {
        vrml::VrmlSettings settings;
        settings.apply_transforms = params.get<bool>("apply_transforms");
        return vrml::read_vrml(input, settings, progress);
    }
};

void register_components(Registrar& r)
{
    r.add_reader(
        {.id = "reader.vrml",
         .display_name = "VRML reader",
         .description = "VRML 2.0 / VRML97 (ISO/IEC 14772-1), also VRML 1.0: every "
                        "IndexedFaceSet with its Coordinate points under the enclosing "
                        "Transforms (DEF/USE followed); polygons become fans. PROTO instances "
                        "and Inline files are not expanded.",
         .version = "1.0",
         .params = {{.key = "apply_transforms",
                     .label = "Apply transforms",
                     .help = "Move coordinates by the enclosing Transform nodes (VRML97 order "
                             "T*C*R*SR*S*-SR*-C); off keeps them as written.",
                     .type = ParamType::Bool,
                     .default_value = true}},
         .extensions = {".wrl", ".vrml"}},
        [] { return std::unique_ptr<Reader>(new VrmlReader); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

// SPDX-License-Identifier: MIT
// Adapter: registers reader.inventor.
#include "inventor_reader.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class InventorReader final : public Reader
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
        inventor::InventorSettings settings;
        settings.apply_transforms = params.get<bool>("apply_transforms");
        return inventor::read_inventor(input, settings, progress);
    }
};

void register_components(Registrar& r)
{
    r.add_reader(
        {.id = "reader.inventor",
         .display_name = "Open Inventor reader",
         .description = "Open Inventor ascii (V1.0, V2.0, V2.1; also VRML 1.0): every "
                        "IndexedFaceSet with its Coordinate3 or VertexProperty coordinates, "
                        "under the Separator/Transform state it is drawn with; polygons become "
                        "fans. Binary Inventor is not supported.",
         .version = "1.0",
         .params = {{.key = "apply_transforms",
                     .label = "Apply transforms",
                     .help = "Move coordinates by the Transform, Translation, Rotation, Scale and "
                             "MatrixTransform nodes in effect; off keeps them as written.",
                     .type = ParamType::Bool,
                     .default_value = true}},
         .extensions = {".iv"}},
        [] { return std::unique_ptr<Reader>(new InventorReader); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

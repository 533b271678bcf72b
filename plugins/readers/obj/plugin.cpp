// SPDX-License-Identifier: MIT
// Adapter: registers reader.obj and writer.obj.
#include "meshdiff/plugin.h"
#include "obj_reader.h"

namespace {

using namespace meshdiff;

class ObjReader final : public Reader
{
public:
    //! Text: the head's own parse (a `.gz` bomb or a file of another format stops there).
    void check_head(const ReadInput& head, std::uint64_t, const ParamSet& params) const override
    {
        check_head_by_parsing(*this, head, params);
    }
    TriangleMesh read(const ReadInput& input, const ParamSet&, Progress& progress) const override
    {
        return obj::read_obj(input, progress);
    }
    std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t total_bytes,
                                     const ParamSet&) const override
    {
        return obj::count_obj(head.bytes, total_bytes);
    }
};

class ObjWriter final : public Writer
{
public:
    std::string write(const TriangleMesh& mesh, const ParamSet&) const override
    {
        return obj::write_obj(mesh);
    }
};

void register_components(Registrar& r)
{
    r.add_reader({.id = "reader.obj",
                  .display_name = "OBJ reader",
                  .description = "Wavefront OBJ, polygonal subset: v (with optional w and r g b "
                                 "colours), vt, vn, f in the i, i/t, i/t/n and i//n forms with "
                                 "negative (relative) indices; polygons become fans; groups, "
                                 "materials, lines, points and free-form statements are ignored.",
                  .version = "1.0",
                  .extensions = {".obj"}},
                 [] { return std::unique_ptr<Reader>(new ObjReader); });
    r.add_writer({.id = "writer.obj",
                  .display_name = "OBJ writer",
                  .description = "Writes Wavefront OBJ with 17 significant digits (doubles "
                                 "round-trip exactly), vertex colours as trailing r g b and "
                                 "normals as vn when the mesh has them.",
                  .version = "1.0",
                  .extensions = {".obj"}},
                 [] { return std::unique_ptr<Writer>(new ObjWriter); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

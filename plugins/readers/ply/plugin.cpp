// SPDX-License-Identifier: MIT
// Adapter: registers reader.ply and writer.ply.
#include "meshdiff/plugin.h"
#include "ply_reader.h"

namespace {

using namespace meshdiff;

class PlyReader final : public Reader
{
public:
    //! Text: the head's own parse (a `.gz` bomb or a file of another format stops there).
    void check_head(const ReadInput& head, std::uint64_t, const ParamSet& params) const override
    {
        check_head_by_parsing(*this, head, params);
    }
    TriangleMesh read(const ReadInput& input, const ParamSet&, Progress& progress) const override
    {
        return ply::read_ply(input, progress);
    }
    std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t,
                                     const ParamSet&) const override
    {
        return ply::count_ply(head.bytes);
    }
};

class PlyWriter final : public Writer
{
public:
    std::string write(const TriangleMesh& mesh, const ParamSet& params) const override
    {
        return ply::write_ply(mesh, params.get<std::string>("format") == "binary");
    }
    void write_to(const TriangleMesh& mesh, const ParamSet& params, ByteSink& out) const override
    {
        ply::write_ply(mesh, params.get<std::string>("format") == "binary", out);
    }
};

void register_components(Registrar& r)
{
    r.add_reader({.id = "reader.ply",
                  .display_name = "PLY (Stanford) reader",
                  .description = "Polygon File Format (Turk, Stanford 1994): ascii, binary little "
                                 "and big endian; every PLY scalar type; face and tristrips "
                                 "elements (polygons become fans, degenerate strip joints are "
                                 "dropped); normals, colours and every other vertex or face "
                                 "property as named fields; unknown elements are skipped.",
                  .version = "1.0",
                  .extensions = {".ply"}},
                 [] { return std::unique_ptr<Reader>(new PlyReader); });
    r.add_writer({.id = "writer.ply",
                  .display_name = "PLY (Stanford) writer",
                  .description = "Writes PLY 1.0: positions as double, normals as float, colours "
                                 "as uchar RGBA, every vertex and face field as a float "
                                 "property; triangles as uchar/int lists.",
                  .version = "1.0",
                  .params = {{.key = "format",
                              .label = "Encoding",
                              .help = "binary: little-endian binary PLY, compact and exact. "
                                      "ascii: text, with the shortest numbers that read back "
                                      "to the same values.",
                              .type = ParamType::Choice,
                              .default_value = std::string("binary"),
                              .choices = {"binary", "ascii"}}},
                  .extensions = {".ply"}},
                 [] { return std::unique_ptr<Writer>(new PlyWriter); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

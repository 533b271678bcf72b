// SPDX-License-Identifier: MIT
// Adapter: registers reader.off and writer.off.
#include "meshdiff/plugin.h"
#include "off_reader.h"

namespace {

using namespace meshdiff;

class OffReader final : public Reader
{
public:
    //! Text: the head's own parse (a `.gz` bomb or a file of another format stops there).
    void check_head(const ReadInput& head, std::uint64_t, const ParamSet& params) const override
    {
        check_head_by_parsing(*this, head, params);
    }
    TriangleMesh read(const ReadInput& input, const ParamSet&, Progress& progress) const override
    {
        TriangleMesh mesh = off::read_off(input, progress);
        progress.check(1.0, "reading OFF");  // the contract kit's "progress reaches 100 %"
        return mesh;
    }
    std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t,
                                     const ParamSet&) const override
    {
        return off::count_off(head.bytes);
    }
};

class OffWriter final : public Writer
{
public:
    std::string write(const TriangleMesh& mesh, const ParamSet&) const override
    {
        return off::write_off(mesh);
    }
};

void register_components(Registrar& r)
{
    r.add_reader({.id = "reader.off",
                  .display_name = "OFF reader",
                  .description = "Object File Format (Geomview): OFF, COFF, NOFF headers, any "
                                 "line ends; the edge count is ignored; polygons become fans.",
                  .version = "1.0",
                  .extensions = {".off"}},
                 [] { return std::unique_ptr<Reader>(new OffReader); });
    r.add_writer({.id = "writer.off",
                  .display_name = "OFF writer",
                  .description = "Writes ascii OFF with 17 significant digits; COFF when the mesh "
                                 "has vertex colours.",
                  .version = "1.0",
                  .extensions = {".off"}},
                 [] { return std::unique_ptr<Writer>(new OffWriter); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

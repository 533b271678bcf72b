// SPDX-License-Identifier: MIT
// Adapter: registers reader.stl.
#include "meshdiff/plugin.h"
#include "stl_reader.h"

namespace {

using namespace meshdiff;

class StlReader final : public Reader
{
public:
    void check_head(const ReadInput& head, std::uint64_t total_bytes,
                    const ParamSet& params) const override
    {
        stl::check_stl_head(*this, head, total_bytes, params);
    }
    TriangleMesh read(const ReadInput& input, const ParamSet& params,
                      Progress& progress) const override
    {
        return stl::read_stl(input, params.get<bool>("weld"), progress);
    }
    std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t total_bytes,
                                     const ParamSet& params) const override
    {
        return stl::count_stl(head.bytes, total_bytes, params.get<bool>("weld"));
    }
};

void register_components(Registrar& r)
{
    r.add_reader({.id = "reader.stl",
                  .display_name = "STL reader",
                  .description = "Stereolithography STL, ascii and binary (told apart by the "
                                 "file size and by whether the text parses, not by the word "
                                 "'solid'); several solids per ascii file; corners welded into "
                                 "shared vertices numbered by first appearance.",
                  .version = "1.0",
                  .params = {{.key = "weld",
                              .label = "Weld vertices",
                              .help = "merge vertices with bit-identical positions; STL stores "
                                      "each triangle's corners separately",
                              .type = ParamType::Bool,
                              .default_value = true}},
                  .extensions = {".stl"}},
                 [] { return std::unique_ptr<Reader>(new StlReader); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

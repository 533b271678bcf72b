// SPDX-License-Identifier: MIT
// Adapter: registers reader.gen for `gen:` URIs.
#include "gen.h"
#include "meshdiff/plugin.h"

namespace {

using namespace meshdiff;

class GenReader final : public Reader
{
public:
    TriangleMesh read(const ReadInput& input, const ParamSet& params, Progress&) const override
    {
        return gen::generate(input.source, params);
    }
    std::optional<MeshCounts> counts(const ReadInput& head, std::uint64_t,
                                     const ParamSet& params) const override
    {
        return gen::counts(head.source, params);
    }
};

void register_components(Registrar& r)
{
    r.add_reader(
        {.id = "reader.gen",
         .display_name = "Analytic shape generator",
         .description = "gen:NAME?key=value&... URIs: sphere (UV), icosphere, torus, cube, plane, "
                        "bumpy (a geodesic sphere of any size with noise bumps, for large "
                        "inputs), and isosurface (marching tetrahedra of a built-in field of blobs with a "
                        "saddle neck and a ring, standing in for the paper's wind-tunnel "
                        "isosurface). Shapes have known area, volume and curvature.",
         .version = "1.0",
         .params = gen::generator_params(),
         .schemes = {"gen"}},
        [] { return std::unique_ptr<Reader>(new GenReader); });
}

}  // namespace

MESHDIFF_PLUGIN(register_components)

// SPDX-License-Identifier: MIT
// Makes the benchmark pair: a fine isosurface (gen:isosurface at RESOLUTION) and its
// meshoptimizer simplification to TARGET faces, both written as binary PLY.
//   bench_make_pair RESOLUTION TARGET FINE.ply COARSE.ply
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <meshoptimizer.h>

#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"

int main(int argc, char** argv)
{
    if (argc != 5) {
        std::fprintf(stderr, "usage: bench_make_pair RESOLUTION TARGET FINE.ply COARSE.ply\n");
        return 2;
    }
    using namespace meshdiff;
    Registry reg;
    for (const auto& d : Registry::default_plugin_dirs()) {
        reg.load_directory(d);
    }
    const TriangleMesh fine = load_mesh(reg, std::string("gen:isosurface?resolution=") + argv[1]);
    const std::size_t target = std::strtoull(argv[2], nullptr, 10);
    std::vector<float> pos;
    for (const Vec3& p : fine.positions) {
        pos.insert(pos.end(), {float(p.x), float(p.y), float(p.z)});
    }
    std::vector<unsigned> idx;
    for (const Face& f : fine.faces) {
        idx.insert(idx.end(), {f[0], f[1], f[2]});
    }
    std::vector<unsigned> out(idx.size());
    float err = 0;
    const std::size_t n =
        meshopt_simplify(out.data(), idx.data(), idx.size(), pos.data(), fine.n_vertices(),
                         sizeof(float) * 3, target * 3, 1.0f, 0, &err);
    TriangleMesh coarse;
    coarse.positions = fine.positions;
    for (std::size_t i = 0; i + 2 < n; i += 3) {
        coarse.faces.push_back({out[i], out[i + 1], out[i + 2]});
    }
    // Drop the vertices the simplification no longer uses.
    std::vector<std::uint32_t> remap(fine.n_vertices(), ~0u);
    TriangleMesh compact;
    for (auto& f : coarse.faces) {
        for (auto& v : f) {
            if (remap[v] == ~0u) {
                remap[v] = static_cast<std::uint32_t>(compact.positions.size());
                compact.positions.push_back(fine.positions[v]);
            }
            v = remap[v];
        }
    }
    compact.faces = coarse.faces;
    save_mesh(reg, fine, argv[3]);
    save_mesh(reg, compact, argv[4]);
    std::printf("fine: %zu faces, coarse: %zu faces (meshoptimizer error %.3g of extent)\n",
                fine.n_faces(), compact.n_faces(), err);
    return 0;
}

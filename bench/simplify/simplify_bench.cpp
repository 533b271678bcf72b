// SPDX-License-Identifier: MIT
// meshdiff side of the simplification benchmark (bench/simplify/run.sh):
//   bench_simplify gen RESOLUTION FINE.off               the gen:isosurface workload
//   bench_simplify quadric IN OUT.off TARGET_FACES [THREADS [heap]]
//                                                        simplifier.quadric, default settings
//                                                        (THREADS 0 = all cores; heap: the
//                                                        heap schedule instead of passes)
//   bench_simplify meshopt IN OUT.off TARGET_FACES       meshoptimizer 0.18 meshopt_simplify
//   bench_simplify hsym FINE COARSE                      symmetric Hausdorff (metric.hausdorff)
// The simplifiers print "seconds S cpu C faces F": wall and CPU time (of the process, all
// threads together) of the simplification alone (no reading/writing); quadric adds
// "error E", its reported_error;
// hsym prints "hsym H fine_to_coarse A coarse_to_fine B" (upper bounds, slack 1e-5 diag).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <meshoptimizer.h>

#include "hausdorff.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "quadric.h"

namespace {

using namespace meshdiff;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TriangleMesh compacted(const std::vector<Vec3>& positions, const std::vector<unsigned>& idx)
{
    TriangleMesh out;
    std::vector<std::uint32_t> remap(positions.size(), ~0u);
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
        Face f{};
        for (int k = 0; k < 3; ++k) {
            const unsigned v = idx[i + k];
            if (remap[v] == ~0u) {
                remap[v] = static_cast<std::uint32_t>(out.positions.size());
                out.positions.push_back(positions[v]);
            }
            f[k] = remap[v];
        }
        out.faces.push_back(f);
    }
    return out;
}

TriangleMesh run_meshopt(const TriangleMesh& in, std::size_t target, double& seconds)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<float> pos;
    pos.reserve(in.n_vertices() * 3);
    for (const Vec3& p : in.positions) pos.insert(pos.end(), {float(p.x), float(p.y), float(p.z)});
    std::vector<unsigned> idx;
    idx.reserve(in.n_faces() * 3);
    for (const Face& f : in.faces) idx.insert(idx.end(), {f[0], f[1], f[2]});
    std::vector<unsigned> out(idx.size());
    float err = 0;
    const std::size_t n =
        meshopt_simplify(out.data(), idx.data(), idx.size(), pos.data(), in.n_vertices(),
                         sizeof(float) * 3, target * 3, 1.0f, 0, &err);
    out.resize(n);
    TriangleMesh r = compacted(in.positions, out);
    seconds = seconds_since(t0);
    return r;
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    if (!((mode == "gen" && argc == 4) || (mode == "hsym" && argc == 4) ||
          (mode == "meshopt" && argc == 5) || (mode == "quadric" && argc >= 5 && argc <= 7))) {
        std::fprintf(stderr,
                     "usage: bench_simplify gen RES FINE.off | quadric IN OUT.off TARGET "
                     "[THREADS [heap]] | meshopt IN OUT.off TARGET | hsym FINE COARSE\n");
        return 2;
    }
    Registry reg;
    for (const auto& d : Registry::default_plugin_dirs()) reg.load_directory(d);
    try {
        if (mode == "gen") {
            const TriangleMesh fine =
                load_mesh(reg, std::string("gen:isosurface?resolution=") + argv[2]);
            save_mesh(reg, fine, argv[3]);
            std::printf("faces %zu vertices %zu diagonal %.6g\n", fine.n_faces(), fine.n_vertices(),
                        bounding_box(fine).diagonal());
            return 0;
        }
        if (mode == "hsym") {
            const TriangleMesh a = load_mesh(reg, argv[2]);
            const TriangleMesh b = load_mesh(reg, argv[3]);
            hausdorff::Settings s;
            s.tolerance = 1e-5 * bounding_box(a).diagonal();
            s.face_bounds = false;
            const double ab = hausdorff::one_sided(a, b, s).upper;
            const double ba = hausdorff::one_sided(b, a, s).upper;
            std::printf("hsym %.4g fine_to_coarse %.4g coarse_to_fine %.4g\n", ab > ba ? ab : ba,
                        ab, ba);
            return 0;
        }
        const TriangleMesh in = load_mesh(reg, argv[2]);
        const std::size_t target = std::strtoull(argv[4], nullptr, 10);
        double seconds = 0;
        TriangleMesh out;
        double reported = -1;
        const std::clock_t c0 = std::clock();
        if (mode == "quadric") {
            const auto t0 = std::chrono::steady_clock::now();
            quadric::Settings settings;
            if (argc > 5)
                settings.threads = std::atoi(argv[5]);
            if (argc > 6 && std::string(argv[6]) == "heap")
                settings.schedule = quadric::Schedule::Heap;
            SimplifyResult r = quadric::simplify(
                in, {SimplifyTarget::Kind::FaceCount, static_cast<double>(target)}, settings);
            seconds = seconds_since(t0);
            out = std::move(r.mesh);
            reported = r.reported_error;
        } else {
            out = run_meshopt(in, target, seconds);
        }
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        save_mesh(reg, out, argv[3]);
        std::printf("seconds %.3f cpu %.3f faces %zu", seconds, cpu, out.n_faces());
        if (reported >= 0)
            std::printf(" error %.4g", reported);
        std::printf("\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_simplify: %s\n", e.what());
        return 1;
    }
    return 0;
}

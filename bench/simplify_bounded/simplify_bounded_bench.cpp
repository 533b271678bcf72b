// SPDX-License-Identifier: MIT
// Times simplifier.envelope or simplifier.jade on one mesh and measures the result.
//   simplify_bounded_bench METHOD MESH TARGET_FACES [EPSILON_REL]
// METHOD is envelope or jade; MESH a file or gen: URI (loaded through the built reader
// plugins); EPSILON_REL envelope's bound as a fraction of the diagonal (default 0.005).
// Prints one line: method, faces in/out, seconds of the simplification alone, the reported
// error and the measured symmetric Hausdorff upper bound (metric.hausdorff, 1e-5 diag).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "envelope.h"
#include "hausdorff.h"
#include "jade.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"

int main(int argc, char** argv)
{
    if (argc < 4 || argc > 5) {
        std::fprintf(stderr,
                     "usage: simplify_bounded_bench envelope|jade MESH TARGET_FACES [EPS_REL]\n");
        return 2;
    }
    using namespace meshdiff;
    const std::string method = argv[1];
    Registry reg;
    for (const auto& d : Registry::default_plugin_dirs()) reg.load_directory(d);
    const TriangleMesh in = load_mesh(reg, argv[2]);
    const std::size_t target = std::strtoull(argv[3], nullptr, 10);
    const double diag = bounding_box(in).diagonal();
    const double eps_rel = argc == 5 ? std::strtod(argv[4], nullptr) : 0.005;

    const auto t0 = std::chrono::steady_clock::now();
    SimplifyResult r;
    if (method == "envelope") {
        envelope::Settings s;
        s.epsilon = eps_rel * diag;
        s.target_faces = target;
        r = envelope::simplify(in, s);
    } else if (method == "jade") {
        jade::Settings s;
        s.target_faces = target;
        r = jade::simplify(in, s);
    } else {
        std::fprintf(stderr, "unknown method '%s'\n", method.c_str());
        return 2;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    hausdorff::Settings hs;
    hs.tolerance = 1e-5 * diag;
    hs.face_bounds = false;
    const double in_to_out = hausdorff::one_sided(in, r.mesh, hs).upper;
    const double out_to_in = hausdorff::one_sided(r.mesh, in, hs).upper;
    std::printf(
        "%s faces %zu -> %zu (target %zu) simplify_s %.2f reported %.6g (%.3g diag) "
        "h_in_out %.6g h_out_in %.6g h_sym %.6g (%.3g diag) warnings %zu\n",
        method.c_str(), in.n_faces(), r.mesh.n_faces(), target, seconds, r.reported_error,
        r.reported_error / diag, in_to_out, out_to_in, std::max(in_to_out, out_to_in),
        std::max(in_to_out, out_to_in) / diag, r.warnings.size());
    for (const auto& [key, value] : r.scalars) std::printf("  %s %.6g\n", key.c_str(), value);
    for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    return 0;
}

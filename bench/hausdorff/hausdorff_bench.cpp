// SPDX-License-Identifier: MIT
// Times metric.hausdorff on two built-in isosurfaces (gen:isosurface at two resolutions).
// Usage: hausdorff_bench [BASE_RES=100] [OTHER_RES=300] [TOLERANCE=1e-4] [THREADS=0]
// Prints one line per stage with wall-clock seconds and the peak resident memory.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>

#include "hausdorff.h"
#include "isosurface.h"
#include "meshdiff/comparison.h"

namespace {

using namespace meshdiff;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t)
{
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

// CPU seconds of the whole process (all threads): fairer than wall time on a shared machine.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Peak resident set size of this process in MiB (Linux), 0 where unknown.
double peak_rss_mib()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmHWM:") {
            double kib = 0;
            status >> kib;
            return kib / 1024;
        }
    }
    return 0;
}

void print(const char* name, const hausdorff::OneSided& h, double wall, double cpu)
{
    std::printf("%-14s lower %.9g upper %.9g gap %.3g  subdivisions %zu exact_queries %zu "
                "peak_heap %zu  %.3f s wall, %.3f s cpu\n",
                name, h.lower, h.upper, h.upper - h.lower, h.subdivisions, h.exact_queries,
                h.peak_heap, wall, cpu);
}

} // namespace

int main(int argc, char** argv)
{
    const int base_res = argc > 1 ? std::atoi(argv[1]) : 100;
    const int other_res = argc > 2 ? std::atoi(argv[2]) : 300;
    const double rel_tol = argc > 3 ? std::atof(argv[3]) : 1e-4;
    const int threads = argc > 4 ? std::atoi(argv[4]) : 0;

    auto t = clock_type::now();
    const TriangleMesh base = gen::marching_tetrahedra(gen::demo_field, 0.5, -1.5, 1.5, base_res);
    const TriangleMesh other = gen::marching_tetrahedra(gen::demo_field, 0.5, -1.5, 1.5, other_res);
    std::printf("meshes         base %zu faces, other %zu faces  %.3f s\n", base.n_faces(),
                other.n_faces(), seconds_since(t));
    const double mesh_mib = peak_rss_mib();

    const auto start = clock_type::now();
    const double cpu_start = cpu_seconds();
    const Comparison cmp(base, other, 0, threads);
    t = clock_type::now();
    double c = cpu_seconds();
    cmp.other_index();
    cmp.base_index();
    std::printf("indices        %.3f s wall, %.3f s cpu\n", seconds_since(t), cpu_seconds() - c);
    t = clock_type::now();
    c = cpu_seconds();
    cmp.pairs();
    cmp.reversed().pairs();
    std::printf("vertex pairs   %.3f s wall, %.3f s cpu\n", seconds_since(t), cpu_seconds() - c);

    const double tol = rel_tol * cmp.diagonal();
    hausdorff::Settings s{.tolerance = tol, .threads = threads, .face_bounds = true};
    t = clock_type::now();
    c = cpu_seconds();
    const hausdorff::OneSided ab = hausdorff::one_sided(base, cmp.other_index(), cmp.pairs(), s);
    print("base_to_other", ab, seconds_since(t), cpu_seconds() - c);
    s.face_bounds = false;
    t = clock_type::now();
    c = cpu_seconds();
    const Comparison& rev = cmp.reversed();
    const hausdorff::OneSided ba = hausdorff::one_sided(other, rev.other_index(), rev.pairs(), s);
    print("other_to_base", ba, seconds_since(t), cpu_seconds() - c);
    const double total = seconds_since(start);
    const double total_cpu = cpu_seconds() - cpu_start;
    const double faces = static_cast<double>(base.n_faces() + other.n_faces());
    std::printf("total          %.3f s wall, %.3f s cpu (indices + pairs + both directions), "
                "tolerance %.3g\n",
                total, total_cpu, tol);
    std::printf("memory         peak RSS %.1f MiB (%.1f after building the meshes), %.0f bytes "
                "per triangle\n",
                peak_rss_mib(), mesh_mib, peak_rss_mib() * 1048576.0 / faces);
    return 0;
}

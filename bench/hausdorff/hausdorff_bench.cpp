// SPDX-License-Identifier: MIT
// Times metric.hausdorff stage by stage on two meshes, by default the built-in isosurface
// (gen:isosurface) at two resolutions.
// Usage: hausdorff_bench [BASE=100] [OTHER=300] [TOLERANCE=1e-4] [THREADS=0]
// BASE and OTHER are isosurface resolutions or mesh files / gen: URIs.
// Set HAUSDORFF_BENCH_CACHE=DIR to keep the generated meshes between runs, and
// HAUSDORFF_BENCH_CHECK=N to check the result against N-step sampling of every face.
// Prints one line per stage with wall-clock seconds and the peak resident memory.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <malloc.h>
#include <string>

#include "hausdorff.h"
#include "isosurface.h"
#include "meshdiff/comparison.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"

namespace {

using namespace meshdiff;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t)
{
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

// CPU seconds of the whole process (all threads): fairer than wall time on a shared machine.
double cpu_seconds()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Resident set size of this process in MiB (Linux: VmRSS now, VmHWM the peak), 0 where unknown.
double rss_mib(const char* which = "VmHWM:")
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == which) {
            double kib = 0;
            status >> kib;
            return kib / 1024;
        }
    }
    return 0;
}

// Returns freed heap memory to the system and restarts the peak count (Linux), so that the
// peak measured afterwards is that of the comparison, not of the mesh generator.
void reset_peak_rss()
{
    malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
}

// The isosurface at `res`, cached as raw arrays in $HAUSDORFF_BENCH_CACHE (if set) because
// generating the fine one takes longer than the comparison.
TriangleMesh isosurface(int res)
{
    const char* dir = std::getenv("HAUSDORFF_BENCH_CACHE");
    const std::string path = dir ? std::string(dir) + "/iso" + std::to_string(res) + ".bin" : "";
    TriangleMesh m;
    if (!path.empty()) {
        std::ifstream in(path, std::ios::binary);
        std::uint64_t nv = 0, nf = 0;
        if (in.read(reinterpret_cast<char*>(&nv), 8) && in.read(reinterpret_cast<char*>(&nf), 8)) {
            m.positions.resize(nv);
            m.faces.resize(nf);
            in.read(reinterpret_cast<char*>(m.positions.data()),
                    static_cast<std::streamsize>(nv * sizeof(Vec3)));
            in.read(reinterpret_cast<char*>(m.faces.data()),
                    static_cast<std::streamsize>(nf * sizeof(Face)));
            if (in) {
                return m;
            }
        }
    }
    m = gen::marching_tetrahedra(gen::demo_field, 0.5, -1.5, 1.5, res);
    if (!path.empty()) {
        std::ofstream out(path, std::ios::binary);
        const std::uint64_t nv = m.n_vertices(), nf = m.n_faces();
        out.write(reinterpret_cast<const char*>(&nv), 8);
        out.write(reinterpret_cast<const char*>(&nf), 8);
        out.write(reinterpret_cast<const char*>(m.positions.data()),
                  static_cast<std::streamsize>(nv * sizeof(Vec3)));
        out.write(reinterpret_cast<const char*>(m.faces.data()),
                  static_cast<std::streamsize>(nf * sizeof(Face)));
    }
    return m;
}

// Independent check (HAUSDORFF_BENCH_CHECK=N): every face of S sampled on a barycentric grid
// of N steps per edge, each sample's exact distance from the BVH. The sampled maximum is a
// lower bound of h, so it must not exceed `upper`, and `lower` must be within the tolerance of
// it; each face's sampled maximum must not exceed that face's bound. \return false on failure.
bool check(const char* name, const TriangleMesh& s, const TriangleBvh& other,
           const hausdorff::OneSided& h, double tol, int n)
{
    double sampled = 0;
    std::size_t bad_faces = 0;
    for (std::size_t f = 0; f < s.n_faces(); ++f) {
        const Vec3& a = s.positions[s.faces[f][0]];
        const Vec3& b = s.positions[s.faces[f][1]];
        const Vec3& c = s.positions[s.faces[f][2]];
        double face_max = 0;
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                face_max =
                    std::max(face_max, other.closest(a * (1 - u - v) + b * u + c * v).distance);
            }
        }
        sampled = std::max(sampled, face_max);
        if (!h.face_upper.empty() && face_max > h.face_upper[f] + 1e-12) {
            ++bad_faces;
        }
    }
    const bool ok =
        sampled <= h.upper + 1e-12 && h.lower >= sampled - tol - 1e-12 && bad_faces == 0;
    std::printf(
        "check %-8s sampled max %.9g in [lower, upper]: %s, faces below their sample: %zu\n", name,
        sampled, ok ? "yes" : "NO", bad_faces);
    return ok;
}

// A number is an isosurface resolution; anything else a mesh file or URI, read by the reader
// plugins (found as the meshdiff program finds them, or in MESHDIFF_PLUGIN_PATH).
TriangleMesh load(Registry& registry, const std::string& arg)
{
    if (!arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos) {
        return isosurface(std::atoi(arg.c_str()));
    }
    if (registry.components().empty()) {
        for (const auto& dir : Registry::default_plugin_dirs()) {
            registry.load_directory(dir);
        }
    }
    return load_mesh(registry, arg);
}

void print(const char* name, const hausdorff::OneSided& h, double wall, double cpu)
{
    std::printf(
        "%-14s lower %.9g upper %.9g gap %.3g  subdivisions %zu exact_queries %zu "
        "peak_heap %zu  %.3f s wall, %.3f s cpu\n",
        name, h.lower, h.upper, h.upper - h.lower, h.subdivisions, h.exact_queries, h.peak_heap,
        wall, cpu);
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string base_arg = argc > 1 ? argv[1] : "100";
    const std::string other_arg = argc > 2 ? argv[2] : "300";
    const double rel_tol = argc > 3 ? std::atof(argv[3]) : 1e-4;
    const int threads = argc > 4 ? std::atoi(argv[4]) : 0;

    auto t = clock_type::now();
    Registry registry;
    const TriangleMesh base = load(registry, base_arg);
    const TriangleMesh other = load(registry, other_arg);
    std::printf("meshes         base %zu faces, other %zu faces  %.3f s\n", base.n_faces(),
                other.n_faces(), seconds_since(t));
    reset_peak_rss();
    const double mesh_mib = rss_mib("VmRSS:");

    // The stages of metric.hausdorff (hausdorff::compute), timed one by one: the shared index
    // of OTHER and BASE's vertex pairs (which metric.distance needs as well), then the two
    // directions (the second builds its own index of BASE).
    const auto start = clock_type::now();
    const double cpu_start = cpu_seconds();
    const Comparison cmp(base, other, 0, threads);
    t = clock_type::now();
    double c = cpu_seconds();
    cmp.other_index();
    std::printf("other index    %.3f s wall, %.3f s cpu (shared), %.1f MiB\n", seconds_since(t),
                cpu_seconds() - c, cmp.other_index().memory_bytes() / 1048576.0);
    t = clock_type::now();
    c = cpu_seconds();
    cmp.pairs();
    std::printf("base pairs     %.3f s wall, %.3f s cpu (shared)\n", seconds_since(t),
                cpu_seconds() - c);

    const double tol = rel_tol * cmp.diagonal();
    hausdorff::Settings s{.tolerance = tol, .threads = threads, .face_bounds = true};
    t = clock_type::now();
    c = cpu_seconds();
    const hausdorff::OneSided ab = hausdorff::one_sided(base, cmp.other_index(), cmp.pairs(), s);
    print("base_to_other", ab, seconds_since(t), cpu_seconds() - c);
    s.face_bounds = false;
    t = clock_type::now();
    c = cpu_seconds();
    const hausdorff::OneSided ba = hausdorff::one_sided(other, base, s);
    print("other_to_base", ba, seconds_since(t), cpu_seconds() - c);
    const double total = seconds_since(start);
    const double total_cpu = cpu_seconds() - cpu_start;
    bool ok = true;
    if (const char* n = std::getenv("HAUSDORFF_BENCH_CHECK")) {
        ok = check("base", base, cmp.other_index(), ab, tol, std::atoi(n)) &&
             check("other", other, cmp.base_index(), ba, tol, std::atoi(n));
    }
    const double faces = static_cast<double>(base.n_faces() + other.n_faces());
    std::printf(
        "total          %.3f s wall, %.3f s cpu (other index + base pairs + both "
        "directions), tolerance %.3g\n",
        total, total_cpu, tol);
    const double peak = rss_mib();
    std::printf(
        "memory         peak RSS %.1f MiB (%.1f with the meshes alone), %.0f bytes per "
        "triangle in all, %.0f beyond the meshes\n",
        peak, mesh_mib, peak * 1048576.0 / faces, (peak - mesh_mib) * 1048576.0 / faces);
    return ok ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// The reference for hausdorff_bench: CGAL's bounded_error_Hausdorff_distance (Polygon Mesh
// Processing, after Tang et al. 2009) on the same two isosurfaces and the same tolerance.
// Usage: hausdorff_cgal_bench [BASE_RES=100] [OTHER_RES=300] [TOLERANCE=1e-4]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>

#include "isosurface.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using clock_type = std::chrono::steady_clock;

Mesh to_cgal(const meshdiff::TriangleMesh& m)
{
    Mesh out;
    std::vector<Mesh::Vertex_index> v;
    v.reserve(m.n_vertices());
    for (const auto& p : m.positions) {
        v.push_back(out.add_vertex({p.x, p.y, p.z}));
    }
    for (const auto& f : m.faces) {
        out.add_face(v[f[0]], v[f[1]], v[f[2]]);
    }
    return out;
}

double seconds_since(clock_type::time_point t)
{
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

// CPU seconds of the whole process (all threads): fairer than wall time on a shared machine.
double cpu_seconds()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv)
{
    namespace pmp = CGAL::Polygon_mesh_processing;
    const int base_res = argc > 1 ? std::atoi(argv[1]) : 100;
    const int other_res = argc > 2 ? std::atoi(argv[2]) : 300;
    const double rel_tol = argc > 3 ? std::atof(argv[3]) : 1e-4;
    const auto base =
        meshdiff::gen::marching_tetrahedra(meshdiff::gen::demo_field, 0.5, -1.5, 1.5, base_res);
    const auto other =
        meshdiff::gen::marching_tetrahedra(meshdiff::gen::demo_field, 0.5, -1.5, 1.5, other_res);
    const Mesh a = to_cgal(base), b = to_cgal(other);
    const double tol = rel_tol * meshdiff::bounding_box(base).diagonal();
    std::printf("meshes         base %zu faces, other %zu faces, tolerance %.3g\n",
                static_cast<std::size_t>(a.number_of_faces()),
                static_cast<std::size_t>(b.number_of_faces()), tol);
    auto t = clock_type::now();
    double c = cpu_seconds();
    const double ab = pmp::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(a, b, tol);
    std::printf("base_to_other  %.9g  %.3f s wall, %.3f s cpu\n", ab, seconds_since(t),
                cpu_seconds() - c);
    t = clock_type::now();
    c = cpu_seconds();
    const double ba = pmp::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(b, a, tol);
    std::printf("other_to_base  %.9g  %.3f s wall, %.3f s cpu\n", ba, seconds_since(t),
                cpu_seconds() - c);
    return 0;
}

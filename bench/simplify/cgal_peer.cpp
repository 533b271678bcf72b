// SPDX-License-Identifier: MIT
// CGAL 5.5 peer: Surface_mesh_simplification::edge_collapse with the Garland-Heckbert plane
// policies (cost and placement) to an edge count of 1.5 x TARGET_FACES (CGAL 5.5 has no face
// count stop predicate; a closed triangle mesh has E = 1.5 F).
//   bench_simplify_cgal IN.off OUT.off TARGET_FACES
// Prints "seconds S cpu C faces F" (wall and CPU time) (the simplification alone, without reading
// and writing).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace SMS = CGAL::Surface_mesh_simplification;

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: bench_simplify_cgal IN.off OUT.off TARGET_FACES\n");
        return 2;
    }
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    const std::size_t target = std::strtoull(argv[3], nullptr, 10);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    SMS::Count_stop_predicate<Mesh> stop(target * 3 / 2);
    SMS::GarlandHeckbert_plane_policies<Mesh, Kernel> policies(mesh);
    SMS::edge_collapse(
        mesh, stop,
        CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
    mesh.collect_garbage();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if (!CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17))) {
        std::fprintf(stderr, "cannot write %s\n", argv[2]);
        return 1;
    }
    std::printf("seconds %.3f cpu %.3f faces %zu\n", s, cpu,
                static_cast<std::size_t>(mesh.number_of_faces()));
    return 0;
}

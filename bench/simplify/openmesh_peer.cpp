// SPDX-License-Identifier: MIT
// OpenMesh 9 peer: Decimater with ModQuadric (Garland-Heckbert, unlimited error) to a face count.
//   bench_simplify_openmesh IN.off OUT.off TARGET_FACES
// Prints "seconds S cpu C faces F" (wall and CPU time) (the decimation alone, without reading and
// writing).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: bench_simplify_openmesh IN.off OUT.off TARGET_FACES\n");
        return 2;
    }
    Mesh mesh;
    if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    const std::size_t target = std::strtoull(argv[3], nullptr, 10);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    OpenMesh::Decimater::DecimaterT<Mesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<Mesh>::Handle quadric;
    decimater.add(quadric);
    decimater.initialize();
    decimater.decimate_to_faces(0, target);
    mesh.garbage_collection();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if (!OpenMesh::IO::write_mesh(mesh, argv[2], OpenMesh::IO::Options::Default, 17)) {
        std::fprintf(stderr, "cannot write %s\n", argv[2]);
        return 1;
    }
    std::printf("seconds %.3f cpu %.3f faces %zu\n", s, cpu, mesh.n_faces());
    return 0;
}

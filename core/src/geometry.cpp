// SPDX-License-Identifier: MIT
#include "meshdiff/geometry.h"

#include "corner_scatter.h"

namespace meshdiff {

std::vector<Vec3> face_normals(const TriangleMesh& mesh)
{
    std::vector<Vec3> n(mesh.n_faces());
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        const Face& t = mesh.faces[f];
        const Vec3& a = mesh.positions[t[0]];
        n[f] = normalized(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
    }
    return n;
}

std::vector<Vec3> vertex_normals(const TriangleMesh& mesh, int threads)
{
    std::vector<Vec3> n(mesh.n_vertices());
    detail::for_faces_by_vertex_range(
        mesh, threads, [&](std::size_t f, std::uint32_t lo, std::uint32_t hi) {
            const Face& t = mesh.faces[f];
            const Vec3& a = mesh.positions[t[0]];
            // The unnormalised cross product is twice the area times the normal: area
            // weighting.
            const Vec3 c = cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
            for (std::uint32_t v : t) {
                if (v - lo < hi - lo) {
                    n[v] += c;
                }
            }
        });
    parallel_for(n.size(), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            n[v] = normalized(n[v]);
        }
    });
    return n;
}

std::vector<double> vertex_areas(const TriangleMesh& mesh, int threads)
{
    std::vector<double> a(mesh.n_vertices(), 0.0);
    detail::for_faces_by_vertex_range(mesh, threads,
                                      [&](std::size_t f, std::uint32_t lo, std::uint32_t hi) {
                                          const double third = face_area(mesh, f) / 3;
                                          for (std::uint32_t v : mesh.faces[f]) {
                                              if (v - lo < hi - lo) {
                                                  a[v] += third;
                                              }
                                          }
                                      });
    return a;
}

double surface_area(const TriangleMesh& mesh)
{
    double sum = 0;
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        sum += face_area(mesh, f);
    }
    return sum;
}

}  // namespace meshdiff

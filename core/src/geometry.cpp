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
    // The doubled-area normal is twice the area times the unit normal: area weighting.
    std::vector<Vec3> n(mesh.n_vertices());
    detail::for_corners_by_vertex_range(
        mesh, threads, [](const Vec3& c) { return c; },
        [&](const Vec3& c, std::uint32_t v) { n[v] += c; });
    parallel_for(n.size(), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            n[v] = normalized(n[v]);
        }
    });
    return n;
}

std::vector<double> vertex_areas(const TriangleMesh& mesh, int threads)
{
    // 0.5 |c| is face_area, the same expression.
    std::vector<double> a(mesh.n_vertices(), 0.0);
    detail::for_corners_by_vertex_range(
        mesh, threads, [](const Vec3& c) { return 0.5 * norm(c) / 3; },
        [&](double third, std::uint32_t v) { a[v] += third; });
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

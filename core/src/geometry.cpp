// SPDX-License-Identifier: MIT
#include "meshdiff/geometry.h"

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

std::vector<Vec3> vertex_normals(const TriangleMesh& mesh)
{
    std::vector<Vec3> n(mesh.n_vertices());
    for (const Face& t : mesh.faces) {
        const Vec3& a = mesh.positions[t[0]];
        // The unnormalised cross product is twice the area times the normal: area weighting.
        const Vec3 c = cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
        for (std::uint32_t v : t) {
            n[v] += c;
        }
    }
    for (auto& v : n) {
        v = normalized(v);
    }
    return n;
}

std::vector<double> vertex_areas(const TriangleMesh& mesh)
{
    std::vector<double> a(mesh.n_vertices(), 0.0);
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        const double third = face_area(mesh, f) / 3;
        for (std::uint32_t v : mesh.faces[f]) {
            a[v] += third;
        }
    }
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

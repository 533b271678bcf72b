// SPDX-License-Identifier: MIT
#include "meshdiff/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/limits.h"

namespace meshdiff {
namespace {

const NamedField* find_field(const std::vector<NamedField>& fields, std::string_view name)
{
    auto it = std::find_if(fields.begin(), fields.end(),
                           [&](const NamedField& f) { return f.name == name; });
    return it == fields.end() ? nullptr : &*it;
}

void put_field(std::vector<NamedField>& fields, std::string name, std::vector<double> values,
               std::size_t expected, const char* element)
{
    if (values.size() != expected) {
        throw InvalidInputError("field '" + name + "' has " + std::to_string(values.size()) +
                                " values for " + std::to_string(expected) + " " + element);
    }
    for (auto& f : fields) {
        if (f.name == name) {
            f.values = std::move(values);
            return;
        }
    }
    fields.push_back({std::move(name), std::move(values)});
}

std::string number(double x)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return text;
}

// The supported range (limits.h): every |coordinate| <= max_coordinate and, for a mesh that must
// have faces, a bounding-box diagonal of at least min_diagonal. The message names the vertex that
// breaks it, or the two vertices that span the widest axis.
void check_range(const TriangleMesh& mesh, const std::string& src, bool require_faces)
{
    if (mesh.positions.empty()) {
        return;
    }
    std::size_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3& p = mesh.positions[v];
        for (int k = 0; k < 3; ++k) {
            if (std::abs(p[k]) > max_coordinate) {
                throw InvalidInputError(
                    src + ": vertex " + std::to_string(v) + ": coordinate " + number(p[k]) +
                    " is beyond the supported range (|x| <= " + number(max_coordinate) + ")");
            }
            if (p[k] < mesh.positions[lo[k]][k]) {
                lo[k] = v;
            }
            if (p[k] > mesh.positions[hi[k]][k]) {
                hi[k] = v;
            }
        }
    }
    if (!require_faces) {
        return;
    }
    int widest = 0;
    double e[3];
    for (int k = 0; k < 3; ++k) {
        e[k] = mesh.positions[hi[k]][k] - mesh.positions[lo[k]][k];
        if (e[k] > e[widest]) {
            widest = k;
        }
    }
    const double diagonal = std::hypot(e[0], e[1], e[2]);  // no underflow of the squares
    if (!(diagonal >= min_diagonal)) {
        throw InvalidInputError(src + ": the bounding-box diagonal " + number(diagonal) +
                                " (vertex " + std::to_string(lo[widest]) + " to vertex " +
                                std::to_string(hi[widest]) + ") is below the supported " +
                                number(min_diagonal));
    }
}

}  // namespace

const NamedField* TriangleMesh::vertex_field(std::string_view name) const
{
    return find_field(vertex_fields, name);
}

const NamedField* TriangleMesh::face_field(std::string_view name) const
{
    return find_field(face_fields, name);
}

void TriangleMesh::set_vertex_field(std::string name, std::vector<double> values)
{
    put_field(vertex_fields, std::move(name), std::move(values), n_vertices(), "vertices");
}

void TriangleMesh::set_face_field(std::string name, std::vector<double> values)
{
    put_field(face_fields, std::move(name), std::move(values), n_faces(), "faces");
}

Aabb bounding_box(const TriangleMesh& mesh)
{
    if (mesh.positions.empty()) {
        return {};
    }
    Aabb box{mesh.positions[0], mesh.positions[0]};
    for (const Vec3& p : mesh.positions) {
        for (int i = 0; i < 3; ++i) {
            box.min[i] = std::min(box.min[i], p[i]);
            box.max[i] = std::max(box.max[i], p[i]);
        }
    }
    return box;
}

void check_mesh(const TriangleMesh& mesh, std::string_view source, bool require_faces)
{
    const std::string src(source);
    if (require_faces && mesh.faces.empty()) {
        throw InvalidInputError(src + ": the mesh has no triangles (" +
                                std::to_string(mesh.n_vertices()) + " vertices, 0 faces)");
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        if (!is_finite(mesh.positions[v])) {
            throw InvalidInputError(src + ": vertex " + std::to_string(v) +
                                    " has a non-finite coordinate");
        }
    }
    check_range(mesh, src, require_faces);
    const std::size_t nv = mesh.n_vertices();
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        for (std::uint32_t i : mesh.faces[f]) {
            if (i >= nv) {
                throw InvalidInputError(src + ": face " + std::to_string(f) + " uses vertex " +
                                        std::to_string(i) + ", but there are " +
                                        std::to_string(nv) + " vertices");
            }
        }
    }
    auto check_size = [&](std::size_t have, std::size_t want, const std::string& what) {
        if (have != 0 && have != want) {
            throw InvalidInputError(src + ": " + what + " has " + std::to_string(have) +
                                    " entries for " + std::to_string(want) + " elements");
        }
    };
    check_size(mesh.normals.size(), nv, "the normal array");
    check_size(mesh.colors.size(), nv, "the colour array");
    for (const auto& f : mesh.vertex_fields) {
        if (f.values.size() != nv) {
            check_size(f.values.size() ? f.values.size() : 1, nv, "vertex field '" + f.name + "'");
        }
    }
    for (const auto& f : mesh.face_fields) {
        if (f.values.size() != mesh.n_faces()) {
            check_size(f.values.size() ? f.values.size() : 1, mesh.n_faces(),
                       "face field '" + f.name + "'");
        }
    }
}

double face_area(const TriangleMesh& mesh, std::size_t f)
{
    const Face& t = mesh.faces[f];
    const Vec3& a = mesh.positions[t[0]];
    return 0.5 * norm(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
}

}  // namespace meshdiff

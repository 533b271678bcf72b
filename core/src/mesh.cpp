// SPDX-License-Identifier: MIT
#include "meshdiff/mesh.h"

#include <algorithm>
#include <string>

#include "meshdiff/errors.h"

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

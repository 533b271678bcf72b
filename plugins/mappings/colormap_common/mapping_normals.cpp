// SPDX-License-Identifier: MIT
#include "mapping_normals.h"

#include <algorithm>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/geometry.h"

namespace meshdiff {

std::vector<Vec3> mapping_unit_normals(const MappingInput& input, std::string_view id)
{
    if (!input.vertex_normals) {
        return vertex_normals(input.mesh);
    }
    if (input.vertex_normals->size() != input.mesh.n_vertices()) {
        throw InvalidInputError(std::string(id) + ": " +
                                std::to_string(input.vertex_normals->size()) +
                                " vertex normals, but the mesh has " +
                                std::to_string(input.mesh.n_vertices()) + " vertices");
    }
    std::vector<Vec3> n(input.vertex_normals->size());
    std::transform(input.vertex_normals->begin(), input.vertex_normals->end(), n.begin(),
                   [](const Vec3& v) { return is_finite(v) ? normalized(v) : Vec3{}; });
    return n;
}

}  // namespace meshdiff

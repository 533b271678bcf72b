// SPDX-License-Identifier: MIT
#include "overlay.h"

#include <string>

#include "colorize.h"
#include "meshdiff/errors.h"

namespace meshdiff::overlay {

Vec3 vertex_centre(const TriangleMesh& mesh)
{
    if (mesh.positions.empty()) {
        throw InvalidInputError("mapping.overlay: a mesh without vertices has no centre");
    }
    Vec3 sum{};
    for (const Vec3& p : mesh.positions) {
        sum += p;
    }
    return sum / static_cast<double>(mesh.positions.size());
}

MappingOutput overlay_meshes(const MappingInput& input, const OverlaySettings& settings)
{
    mapping::check_field(input, "mapping.overlay");
    if (!input.other) {
        throw InvalidInputError(
            "mapping.overlay: needs the other mesh of the comparison (MappingInput::other)");
    }
    const TriangleMesh& other = *input.other;
    MappingOutput out;
    out.colors.assign(input.mesh.n_vertices(), settings.base_color);
    out.mesh_offset = -vertex_centre(input.mesh);

    const Vec3 shift = -vertex_centre(other);
    out.geometry.positions.reserve(other.positions.size());
    for (const Vec3& p : other.positions) {
        out.geometry.positions.push_back(p + shift);
    }
    out.geometry.faces = other.faces;
    out.geometry.normals = other.normals;
    out.geometry.colors.assign(other.n_vertices(), settings.other_color);

    out.legend.push_back(
        {settings.base_color, "BASE: " + std::to_string(input.mesh.n_vertices()) + " vertices, " +
                                  std::to_string(input.mesh.n_faces()) + " faces"});
    out.legend.push_back({settings.other_color, "OTHER: " + std::to_string(other.n_vertices()) +
                                                    " vertices, " +
                                                    std::to_string(other.n_faces()) + " faces"});
    return out;
}

}  // namespace meshdiff::overlay

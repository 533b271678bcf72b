// SPDX-License-Identifier: MIT
// The core mesh: a plain indexed triangle mesh with optional per-vertex attributes and named
// scalar fields. Plugins convert to halfedge structures (OpenMesh, ...) internally; interfaces
// exchange only this value type (STYLE §9.1).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/vec3.h"

namespace meshdiff {

//! Three vertex indices, counter-clockwise seen from outside (right-hand normal).
using Face = std::array<std::uint32_t, 3>;

//! Linear RGBA colour, each channel in [0, 1].
struct Rgba
{
    float r = 0, g = 0, b = 0, a = 1;
    friend constexpr bool operator==(const Rgba&, const Rgba&) = default;
};

//! A named scalar per vertex or per face. `values.size()` equals the element count.
struct NamedField
{
    std::string name;
    std::vector<double> values;
};

//! \brief Indexed triangle mesh in double precision.
//!
//! Vertices keep the order and indices of their file (STL: first appearance after welding) and
//! unreferenced vertices are kept, so vertex i of every output is vertex i of the input.
//! Invariants checked by check_mesh(): every index < positions.size(), every coordinate finite,
//! `normals` and `colors` empty or one per vertex, every field one value per element.
struct MESHDIFF_CORE_API TriangleMesh
{
    std::vector<Vec3> positions;
    std::vector<Face> faces;
    std::vector<Vec3> normals;  //!< empty, or one per vertex (as read; not renormalised)
    std::vector<Rgba> colors;   //!< empty, or one per vertex
    std::vector<NamedField> vertex_fields;  //!< extra per-vertex properties (PLY `confidence`, ...)
    std::vector<NamedField> face_fields;    //!< extra per-face properties
    //! Polygons in the source before triangulation (0 when the source had only triangles or the
    //! mesh was generated). A quad file of 12 faces has 12 here and 24 triangles in `faces`.
    std::size_t source_polygons = 0;

    std::size_t n_vertices() const { return positions.size(); }
    std::size_t n_faces() const { return faces.size(); }
    bool empty() const { return faces.empty(); }

    //! \return the field, or nullptr when there is none of that name.
    const NamedField* vertex_field(std::string_view name) const;
    const NamedField* face_field(std::string_view name) const;
    //! Adds or replaces a per-vertex field. \throw InvalidInputError when the size is wrong.
    void set_vertex_field(std::string name, std::vector<double> values);
    //! Adds or replaces a per-face field. \throw InvalidInputError when the size is wrong.
    void set_face_field(std::string name, std::vector<double> values);
};

//! Axis-aligned bounding box of the vertex positions (all of them, referenced or not).
struct Aabb
{
    Vec3 min, max;
    //! Length of the diagonal; 0 for a single point or an empty mesh.
    double diagonal() const { return norm(max - min); }
};

//! \return the bounding box, or a zero box at the origin for a mesh without vertices.
MESHDIFF_CORE_API Aabb bounding_box(const TriangleMesh& mesh);

//! \brief Checks the invariants of TriangleMesh.
//! \param source file or URI named in the message.
//! \param require_faces when true, a mesh without triangles is rejected as empty.
//! \throw InvalidInputError "SOURCE: face 12 uses vertex 99, but there are 50 vertices" and
//!        similar one-line messages naming the first bad element.
MESHDIFF_CORE_API void check_mesh(const TriangleMesh& mesh, std::string_view source,
                                  bool require_faces = true);

//! Area of triangle f (mesh units squared).
MESHDIFF_CORE_API double face_area(const TriangleMesh& mesh, std::size_t f);

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// What the VRML and Inventor readers share after parsing: 4x4 transforms and a builder that
// turns (coordinates, transform, coordIndex) triples into one TriangleMesh, checking each
// index and coordinate against the file.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "meshdiff/mesh.h"
#include "meshdiff/vec3.h"
#include "scene_parser.h"

namespace meshdiff::scene {

//! \brief A 4x4 matrix acting on column vectors: p' = M p. Row 3 is (0 0 0 1) except for the
//! rare projective Inventor MatrixTransform, which apply() divides by.
struct Matrix4
{
    std::array<std::array<double, 4>, 4> m{};

    static Matrix4 identity();
    static Matrix4 translation(const Vec3& t);
    static Matrix4 scaling(const Vec3& s);
    //! Right-handed rotation by `angle` radians about `axis`; identity when the axis is zero.
    static Matrix4 rotation(const Vec3& axis, double angle);

    //! The transformed point (homogeneous divide when row 3 is not (0 0 0 1)).
    Vec3 apply(const Vec3& p) const;
    //! Determinant of the upper-left 3x3 block: negative for a mirroring transform.
    double determinant3() const;

    friend Matrix4 operator*(const Matrix4& a, const Matrix4& b);
};

//! \brief The VRML97 / Inventor Transform node: T * C * R * SR * S * SR^-1 * C^-1 (scale about
//! `center` along the axes rotated by scale orientation, then rotation about `center`, then
//! translation). Rotations are (axis, angle in radians).
Matrix4 transform_matrix(const Vec3& translation, const Vec3& rotation_axis, double rotation_angle,
                         const Vec3& scale, const Vec3& scale_axis, double scale_angle,
                         const Vec3& center);

//! \brief An SFRotation field (`x y z angle`) as a matrix; identity when the node lacks it.
//! \throw IOError when the field does not hold exactly 4 numbers.
Matrix4 rotation_field(const std::string& source, const Node& node, std::string_view name);

//! \brief Accumulates the face sets of one file into a TriangleMesh.
//!
//! Vertices are emitted once per distinct (coordinate node, transform) pair, in the order the
//! pairs are first used: face sets that share a coordinate node under the same transform share
//! its vertices; the same node under another transform (instancing through USE, or an
//! Inventor Coordinate3 used after a further Transform) is emitted again, transformed.
//!
//! The builder also bounds the work a small file can ask for through USE: visited nodes plus
//! emitted vertices plus triangles stay under max(64 x file bytes, 1M).
class MeshBuilder
{
public:
    //! \param source file name for messages. \param input_bytes size of the file.
    MeshBuilder(std::string source, std::size_t input_bytes);

    //! Counts one node visit toward the work bound. \throw InvalidInputError past the bound.
    void visit(const Node& node);

    //! Where the points of one coordinate node start and how many there are.
    struct Block
    {
        std::uint32_t first = 0;
        std::size_t count = 0;
    };

    //! \brief The vertices of `coords` (its `points` field; nullptr = no points) under `matrix`,
    //! emitting them on first use of the pair.
    //! \throw IOError when the field holds a non-number or a count that is not a multiple of 3;
    //!        InvalidInputError "SOURCE:LINE: point K of Coordinate3 is not finite" (also when
    //!        only the transform makes it so) and past the work bound.
    Block vertices(const Node& coords, const Field* points, const Matrix4& matrix);

    //! \brief Adds the polygons of a coordIndex field: -1 ends a polygon, the last one may lack
    //! it, two -1 in a row make an empty polygon that is skipped. Polygons are fans from their
    //! first corner; `reverse` flips their winding (clockwise input, mirroring transforms).
    //! \throw IOError for a non-number or a non-integer index; InvalidInputError for an index
    //!        outside the block, a polygon of 1 or 2 corners, or past the work bound.
    void polygons(const Field& index, const Block& block, bool reverse);

    //! \brief The finished mesh; `source_polygons` is set when a polygon had more than 3 corners.
    //! \param last_line the file's last line, named when there are no faces.
    //! \throw InvalidInputError "SOURCE:LINE: the file has no faces ..." when nothing was added.
    TriangleMesh finish(std::size_t last_line);

private:
    void spend(std::size_t work, std::size_t line);

    struct Key
    {
        std::uintptr_t node;
        std::array<std::uint64_t, 16> bits;  //!< the matrix bit for bit: exact and totally ordered
        auto operator<=>(const Key&) const = default;
    };

    std::string source_;
    std::size_t budget_;
    std::size_t spent_ = 0;
    std::size_t polygons_ = 0;
    bool any_polygon_ = false;
    std::map<Key, Block> blocks_;
    TriangleMesh mesh_;
};

}  // namespace meshdiff::scene

// SPDX-License-Identifier: MIT
// The editable mesh both error-bounded simplifiers (simplifier.envelope, simplifier.jade) work
// on: flat face and vertex-star arrays and the half-edge collapse u -> v, which is also a
// Schroeder vertex removal of u whose hole is fanned from v (Schroeder, Zarge, Lorensen 1992).
// Output vertices are input vertices, so vertex_origin is exact and positions never move.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "meshdiff/mesh.h"

namespace meshdiff::bounded {

//! \brief One planned half-edge collapse u -> v: every face of u that holds v disappears and u
//! is replaced by v in the others.
struct CollapsePlan
{
    std::uint32_t u = 0, v = 0;
    std::vector<std::uint32_t> removed;   //!< faces holding both u and v
    std::vector<std::uint32_t> modified;  //!< the other faces of u (their ids are kept)
    std::vector<Face> new_faces;          //!< the corners of `modified` after the collapse
};

//! \brief Faces, vertex stars and a classification of the vertices of a mesh being decimated.
//!
//! Only collapses that keep a manifold neighbourhood manifold are allowed (plan_collapse):
//! a vertex on a non-manifold or inconsistently oriented edge, on a degenerate face, or whose
//! faces form more than one fan is locked and never moves or receives a collapse, so
//! non-manifold inputs are simplified away from their defects and never made worse there.
class DynamicMesh
{
public:
    //! \pre check_mesh(input). The mesh must outlive this object.
    explicit DynamicMesh(const TriangleMesh& input);

    const TriangleMesh& input() const { return *input_; }
    const Vec3& position(std::uint32_t v) const { return input_->positions[v]; }
    const Face& face(std::uint32_t f) const { return faces_[f]; }
    bool alive(std::uint32_t f) const { return alive_[f] != 0; }
    std::size_t face_count() const { return face_count_; }
    const std::vector<std::uint32_t>& star(std::uint32_t v) const { return star_[v]; }
    //! True when u may be the removed end of a collapse (interior or boundary, not locked).
    bool removable(std::uint32_t u) const { return state_[u] == interior || state_[u] == boundary; }
    std::size_t locked_vertices() const;

    //! The distinct neighbours of v, ascending, into `out`.
    void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const;

    //! \brief Checks the collapse u -> v and fills `plan`.
    //! Rejects (returns false) when: u or v is locked or removed, (u, v) is not an edge with one
    //! or two faces, u is on the boundary and (u, v) is not a boundary edge, the link condition
    //! fails (a common neighbour that is not opposite the edge: the genus would change), a face
    //! would be duplicated or nothing of u's star would remain, or a face would flip or lose its
    //! area: its new normal must keep a positive dot product with its old one, and the angle
    //! between them must not exceed the angle whose cosine is `min_normal_cos`.
    //! `ring_u`, when given, is neighbours(u) (saves recomputing it for each v). `ring_v`, when
    //! given, is where neighbours(v) is made; else the mesh's own storage, so that calls at
    //! once on several threads must each give their own.
    bool plan_collapse(std::uint32_t u, std::uint32_t v, double min_normal_cos, CollapsePlan& plan,
                       const std::vector<std::uint32_t>* ring_u = nullptr,
                       std::vector<std::uint32_t>* ring_v = nullptr) const;
    //! Applies a plan returned by plan_collapse for the current state.
    void apply(const CollapsePlan& plan);

    //! \brief The current mesh: the surviving referenced vertices in input order, and for each
    //! its input index. Normals and colours of the kept vertices are copied.
    TriangleMesh extract(std::vector<std::uint32_t>& vertex_origin) const;

private:
    enum : std::uint8_t { interior, boundary, locked, removed };
    void classify();
    const TriangleMesh* input_;
    std::vector<Face> faces_;
    std::vector<std::uint8_t> alive_;
    std::vector<std::vector<std::uint32_t>> star_;
    std::vector<std::uint8_t> state_;
    std::size_t face_count_ = 0;
    mutable std::vector<std::uint32_t> scratch_u_, scratch_v_;
};

//! Unnormalised normal (b − a) × (c − a) of a triangle; twice its area in length.
inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return cross(b - a, c - a);
}

}  // namespace meshdiff::bounded

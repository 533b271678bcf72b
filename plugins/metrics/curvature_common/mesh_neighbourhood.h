// SPDX-License-Identifier: MIT
// The per-vertex neighbourhood shared by the three curvature metrics (paper §3.2, DESIGN §3):
// edge -> faces adjacency, corner angles, incident areas, and the classification of every vertex
// as boundary, non-manifold, degenerate or unreferenced.
//
// A library of its own (curvature_common) that the three curvature plugins link; the stars and
// the boundary and non-manifold marks come from core's MeshAdjacency.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/mesh.h"
#include "meshdiff/mesh_adjacency.h"

namespace meshdiff::curvature {

//! \brief Bits of the per-vertex classification, as written to the `<metric>_flags` field.
//!
//! A vertex may carry several bits. Boundary and NonManifold vertices keep a value; Degenerate,
//! Unreferenced and NoTwoFaceEdge vertices get NaN (a value the metric cannot define), so that
//! the core Stats count them as `nonfinite` instead of averaging them.
enum class VertexFlag : std::uint8_t {
    Boundary = 1,      //!< on an edge with exactly one face: the boundary formula is used
    NonManifold = 2,   //!< on an edge with more than two faces, or its faces form several fans
    Degenerate = 4,    //!< referenced, but every incident triangle has zero area: NaN
    Unreferenced = 8,  //!< no triangle uses it: NaN
    //! Edge curvature only: referenced and not degenerate, but no incident edge has exactly two
    //! non-degenerate faces, so eq. 5 has no term: NaN.
    NoTwoFaceEdge = 16,
    //! Mean curvature only: not degenerate, but a zero-area face (not a collapsed one) touches
    //! it, whose cotangents have no limit (on a crease the value depends on how the face
    //! degenerated): NaN.
    DegenerateNeighbour = 32,
};

//! The bit of a flag, to OR into a bitmask.
constexpr std::uint8_t bit(VertexFlag flag)
{
    return static_cast<std::uint8_t>(flag);
}
//! \return whether `bits` contains `flag`.
constexpr bool has(std::uint8_t bits, VertexFlag flag)
{
    return (bits & bit(flag)) != 0;
}

//! The flags that make a curvature value NaN.
constexpr std::uint8_t undefined_bits =
    bit(VertexFlag::Degenerate) | bit(VertexFlag::Unreferenced) | bit(VertexFlag::NoTwoFaceEdge) |
    bit(VertexFlag::DegenerateNeighbour);

//! \brief Per-vertex flags of one mesh and how many vertices carry each flag.
struct CurvatureFlags
{
    std::vector<std::uint8_t> bits;  //!< one per vertex, an OR of VertexFlag bits
    std::size_t boundary = 0;
    std::size_t non_manifold = 0;
    std::size_t degenerate = 0;
    std::size_t unreferenced = 0;
    std::size_t no_two_face_edge = 0;
    std::size_t degenerate_neighbour = 0;

    //! The flags with counts taken from `bits`.
    static CurvatureFlags from_bits(std::vector<std::uint8_t> bits);
    //! Vertices whose value is NaN: degenerate + unreferenced + no_two_face_edge +
    //! degenerate_neighbour (a NaN vertex carries exactly one of those bits).
    std::size_t undefined() const
    {
        return degenerate + unreferenced + no_two_face_edge + degenerate_neighbour;
    }
};

//! \brief Interior angles at the corners a, b, c of a triangle, in radians, each in [0, π].
//! Computed as atan2(|u × w|, u · w), which stays accurate for small and near-π angles and gives
//! 0 (never NaN) for a corner with a zero-length side; for a collinear triangle the middle
//! corner gets π and the others 0, so the angles still add up to π.
std::array<double, 3> corner_angles(const Vec3& a, const Vec3& b, const Vec3& c);

//! \brief corner_angles(a, b, c)[k], computed by the same expressions (bit-identical) without
//! the other two arctangents. \pre k is 0, 1 or 2.
double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c, int k);

//! \brief Whether a triangle counts as zero-area: a repeated corner index, |ab × ac| at most
//! 1e-12 of its longest edge squared (zero up to rounding, independent of scale and position),
//! or |ab × ac| below 1e-300 (a division by such an area would overflow).
//! \pre every index of `face` is a vertex of `mesh`.
bool is_degenerate_face(const TriangleMesh& mesh, const Face& face);

//! \brief The neighbourhood of every vertex of one mesh, built once in O(V + F log d) time
//! (d the largest vertex degree) and O(V + F) memory (1 byte per face and 9 per vertex, over
//! the core MeshAdjacency it shares), with no per-vertex allocation: the faces of every vertex
//! (its star, from the adjacency), the vertex classification and incident areas. The metrics walk
//! the stars vertex by vertex, so their passes run in parallel and add up each vertex's terms in
//! face order, the order of a face-by-face pass (the same sums to the last bit).
//!
//! Classification (the definitions of metric.topology's non-manifold vertices and degenerate
//! faces):
//!  - Unreferenced: no face uses the vertex (only that bit is set).
//!  - Degenerate: every face using the vertex is degenerate (is_degenerate_face); its incident
//!    area is 0.
//!  - Boundary: the vertex is on an edge that exactly one face uses.
//!  - NonManifold: the vertex is on an edge that more than two faces use, or its faces form more
//!    than one fan (two faces are in one fan when they share an edge through the vertex).
//! Faces with a repeated corner index have no edges and join no fan: they only mark their
//! vertices referenced (metric.topology instead pairs such a face's two half-edges of the same
//! edge, which can make its vertices non-manifold there).
//!
//! \note Holds a reference to the mesh, which must outlive it.
class MeshNeighbourhood
{
public:
    //! \param threads as for parallel_for (0 = all cores); the result does not depend on it.
    //! \throw InvalidInputError when an index is out of range, a coordinate is not finite, or
    //!        the mesh has 2^32 / 3 faces or more.
    explicit MeshNeighbourhood(const TriangleMesh& mesh, int threads = 1);
    //! A temporary mesh would dangle.
    explicit MeshNeighbourhood(TriangleMesh&&, int = 1) = delete;
    //! The same over a core adjacency that others share (shared_adjacency): the stars and the
    //! boundary and non-manifold marks are read from it, not built again.
    //! \pre the adjacency's mesh passed check_mesh (as the constructor above checks).
    MeshNeighbourhood(std::shared_ptr<const MeshAdjacency> adjacency, int threads);

    const TriangleMesh& mesh() const { return adjacency_->mesh(); }
    //! The core adjacency the stars come from.
    const MeshAdjacency& adjacency() const { return *adjacency_; }
    //! Per vertex: Boundary | NonManifold | Degenerate | Unreferenced bits (never NoTwoFaceEdge).
    const std::vector<std::uint8_t>& vertex_flags() const { return flags_; }
    //! Per vertex: A, the total area of the non-degenerate incident triangles (mesh units
    //! squared); A > 0 exactly when the vertex is neither degenerate nor unreferenced.
    const std::vector<double>& incident_area() const { return area_; }
    //! The faces that use vertex v, in increasing order; a face that repeats v (collapsed) is
    //! listed once per corner. \pre v < mesh().n_vertices().
    std::span<const std::uint32_t> faces_of(std::size_t v) const { return adjacency_->faces_of(v); }
    //! \return whether face f is degenerate (is_degenerate_face). \pre f < mesh().n_faces().
    bool face_degenerate(std::size_t f) const { return face_degenerate_[f] != 0; }
    //! \return whether face f has a repeated corner index. \pre f < mesh().n_faces().
    bool face_collapsed(std::size_t f) const { return face_degenerate_[f] == collapsed_; }
    //! The vertex flags with their counts.
    CurvatureFlags flags() const { return CurvatureFlags::from_bits(flags_); }

private:
    static constexpr std::uint8_t collapsed_ = 2;  // face_degenerate_ value of a repeated index
    std::shared_ptr<const MeshAdjacency> adjacency_;
    std::vector<std::uint8_t> flags_;
    std::vector<double> area_;
    std::vector<std::uint8_t> face_degenerate_;  // 0 good, 1 zero area, collapsed_ repeated index
};

//! \brief meshdiff::for_each_edge_of over the neighbourhood's adjacency: fn(w, halves, n) for
//! every edge (v, w) of the non-collapsed faces of v, in increasing w.
template <class Fn>
void for_each_edge_of(const MeshNeighbourhood& nb, std::uint32_t v,
                      std::vector<std::uint64_t>& scratch, Fn&& fn)
{
    meshdiff::for_each_edge_of(nb.adjacency(), v, scratch, std::forward<Fn>(fn));
}

//! \brief The neighbourhood of `mesh` (base() or other() of `cmp`), built at most once per
//! comparison and shared by the curvature metrics of both directions (Comparison::cached),
//! on cmp.threads() threads.
//! \throw as the MeshNeighbourhood constructor.
std::shared_ptr<const MeshNeighbourhood> shared_neighbourhood(const Comparison& cmp,
                                                              const TriangleMesh& mesh);

//! The Comparison::cached key of shared_neighbourhood(): a curvature metric declares it
//! (MetricContributions::cached_keys) so that the engine frees the neighbourhoods after the
//! last one.
const std::string& neighbourhood_cache_key();

}  // namespace meshdiff::curvature

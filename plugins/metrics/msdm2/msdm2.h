// SPDX-License-Identifier: MIT
// metric.msdm2: MSDM2, the multiscale mesh structural distortion measure of G. Lavoué, "A
// Multiscale Metric for 3D Mesh Visual Quality Assessment", Computer Graphics Forum 30(5), 2011,
// with the choices of the author's reference implementation (MEPP2, FEVV filter
// `process_msdm2_multires`, Filters/CGAL/Surface_mesh/msdm2.h); NOTES.md lists them.
//
//   pivot P (its vertices carry the local map), other O, L = largest side of P's bounding box
//   for every vertex p of P: q(p) = closest point of O, on the face f(p)
//   for every scale s = 0 .. S-1, r = (base_radius + s · radius_step) · L:
//       for X = P and O, every vertex v of X:
//           T(v) = Σ over the edges e walked from v inside the ball B(v, r) (clipped to it) of
//                  β(e) |e| ê êᵀ / (π r²)      β(e) = asin((n1 × n2) · ê), the signed dihedral
//                  angle (Cohen-Steiner & Morvan's normal-cycle tensor, 2003)
//           K_X(v) = L · (|λ1| + |λ2|) / 2    λ1, λ2 the eigenvalues of T(v) of largest magnitude
//       K'(p) = K_O at q(p): the corners of f(p), weighted by the areas of the triangles that
//               p makes with the opposite sides (the reference's interpolation)
//       for every vertex p of P, the window of radius h = window_factor · r around p:
//           samples x = p, the vertices reached from p along outward edges inside B(p, h), and
//           the points where such edges leave the ball; each with K_P(x) and, at its image x'
//           (the closest points q of the same vertices, interpolated alike), K'(x)
//           w = exp(−|x − p|² / 2σ²), w' = exp(−|x' − q(p)|² / 2σ²), σ = h / 2
//           μ = Σ w K_P / Σ w, μ' = Σ w' K' / Σ w', σ1² = Σ w (K_P − μ)² / Σ w,
//           σ2² = Σ w' (K' − μ')² / Σ w', σ12 = Σ w' (K_P − μ)(K' − μ') / Σ w
//           local_s(p) = (|μ − μ'| / (max(μ, μ') + 1) + |σ1 − σ2| / (max(σ1, σ2) + 1)
//                         + ½ |σ1 σ2 − σ12| / (σ1 σ2 + 1)) / 2.5
//   local(p) = mean over the scales of local_s(p)
//   MSDM2(P, O) = (mean over p of local(p)^k)^(1/k), k the pooling exponent (3)
//
// Every per-vertex pass runs in parallel and sums each vertex's terms in an order fixed by the
// mesh, so the results are the same at any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/mesh.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/progress.h"

namespace meshdiff::msdm2 {

//! \brief The parameters of MSDM2. Radii are fractions of the largest side of the pivot mesh's
//! bounding box (the reference's `maxdim`), so a mesh and a scaled copy of it give one value.
struct Settings
{
    int scales = 3;               //!< number of scales S (the reference: 3)
    double base_radius = 0.002;   //!< curvature radius of the first scale (fraction of L)
    double radius_step = 0.001;   //!< added to the curvature radius at each further scale
    double window_factor = 5;     //!< window radius / curvature radius (the reference: 5)
    double pooling_exponent = 3;  //!< Minkowski exponent k of the global pooling
};

//! \brief The edges of a mesh as the ball walks read them: per vertex its distinct neighbours
//! (CSR, in increasing index) and per directed edge the signed dihedral angle β of eq. T(v).
//!
//! β(v → w) = asin(clamp((n1 × n2) · ê)), ê = (w − v)/|w − v|, n1 the unit normal of the face
//! holding the directed edge w → v, n2 that of the face holding v → w (the reference's
//! convention; the same value seen from either end). β = 0 where the edge is on a boundary, has
//! three or more faces, joins two faces of opposite orientation or has zero length: those edges
//! add nothing to the tensor (as the reference's border edges), but the walks cross them.
//! 8 bytes per directed edge (about 12 per face) and 4 per vertex; β is stored as a float.
class EdgeGraph
{
public:
    //! \param threads as for parallel_for (0 = all cores); the graph does not depend on it.
    EdgeGraph(const MeshAdjacency& adjacency, int threads);

    const TriangleMesh& mesh() const { return *mesh_; }
    std::size_t n_vertices() const { return offsets_.size() - 1; }
    //! The distinct neighbours of v, in increasing index. \pre v < n_vertices().
    std::span<const std::uint32_t> neighbours(std::size_t v) const
    {
        return {neighbours_.data() + offsets_[v], neighbours_.data() + offsets_[v + 1]};
    }
    //! β of the directed edges v → neighbours(v)[i], same order.
    std::span<const float> angles(std::size_t v) const
    {
        return {angles_.data() + offsets_[v], angles_.data() + offsets_[v + 1]};
    }
    std::size_t memory_bytes() const;

private:
    const TriangleMesh* mesh_;
    std::vector<std::uint32_t> offsets_;
    std::vector<std::uint32_t> neighbours_;
    std::vector<float> angles_;
};

//! \brief K(v) = scale · (|λ1| + |λ2|) / 2 for every vertex (see the header sketch): the mean of
//! the two principal curvature magnitudes of the normal-cycle tensor over the ball of `radius`
//! (mesh units) around v, walked as the reference walks it, times `scale` (MSDM2 passes L).
//! An unreferenced vertex, or one with no edge of nonzero β in its ball, gets 0.
//! \param threads as for parallel_for; the values do not depend on it.
//! \pre radius > 0.
std::vector<double> curvature(const EdgeGraph& graph, double radius, double scale, int threads);

//! \brief The reference's rule on one face: the value of a per-vertex field of `other` at
//! pivot vertex position `p`, the corners of `face` weighted by the areas (Heron) of the
//! triangles that the unprojected p makes with the opposite sides; the plain mean when all three
//! areas are 0, and a corner's own value when p is at that corner.
double face_matched_value(const TriangleMesh& other, std::uint32_t face, const Vec3& p,
                          std::span<const double> values);

//! \brief K'(p) of the header: face_matched_value on `face` when the closest point q is inside it
//! (`corners`, the bitmask of the corners with nonzero barycentric weight, is 7); when q is on an
//! edge or at a vertex, the mean of face_matched_value over the faces sharing that edge or vertex
//! (collapsed ones left out), so that the value does not depend on which of them the closest-point
//! query returned (the reference takes whichever its AABB tree met first, which makes its map noisy
//! where q is a vertex: a vertex displaced along its normal). A vertex p that is exactly at q's
//! vertex reads that vertex's value. \param other the adjacency of the mesh the pair is on.
double matched_value(const MeshAdjacency& other, std::uint32_t face, std::uint8_t corners,
                     const Vec3& p, std::span<const double> values);

//! The result of one direction.
struct Direction
{
    //! local(p) per pivot vertex, >= 0 (0: identical windows; mostly below 1, the structure term
    //! passes 1 where the two curvatures are anti-correlated); NaN for an unreferenced vertex.
    std::vector<double> local;
    //! MSDM2(P, O): the pooled value over the vertices with a finite local value (NaN if none).
    double global = std::numeric_limits<double>::quiet_NaN();
    std::size_t undefined = 0;  //!< vertices whose local value is NaN (unreferenced)
};

//! MSDM2 of BASE against OTHER and, when asked, the reverse.
struct Result
{
    Direction base_to_other;                 //!< BASE as the pivot: the local map lives on BASE
    std::optional<Direction> other_to_base;  //!< OTHER as the pivot
    //! (base_to_other + other_to_base) / 2; NaN without the reverse direction.
    double symmetric = std::numeric_limits<double>::quiet_NaN();
};

//! \brief MSDM2 between the meshes of `cmp`, from its comparison pairs (both directions when
//! `both_directions`) and the shared adjacencies.
//!
//! \note A mesh against itself gives exactly 0 at every referenced vertex: the closest point of
//! a vertex is that vertex, whose value is read as is, and identical windows score 0.
//! \note Boundary, non-manifold and degenerate vertices get a value (boundary and non-manifold
//! edges add no curvature, as the reference's border edges); unreferenced vertices are NaN.
//! \throw InvalidInputError for settings out of range; Cancelled when `progress` asks.
Result compute(const Comparison& cmp, const Settings& settings, bool both_directions,
               Progress& progress = Progress::none());

}  // namespace meshdiff::msdm2

// SPDX-License-Identifier: MIT
// metric.hausdorff: bounded-error Hausdorff distance over the whole surface (DESIGN §3), by
// best-first subdivision with the convexity bound of Tang, Lee, Kim, Sankaranarayanan, Manocha
// ("Interactive Hausdorff distance computation for general polygonal models", SIGGRAPH 2009)
// and a projection bound for coarse triangles over fine surfaces (meshdiff/projection_bound.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/mesh.h"
#include "meshdiff/mesh_adjacency.h"
#include "meshdiff/progress.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff::hausdorff {

//! \brief How one direction is computed.
struct Settings
{
    //! Absolute bound on upper − lower, in mesh units (the plugin's `tolerance` times BASE's
    //! bounding-box diagonal). \pre tolerance > 0 and finite.
    double tolerance = 0;
    int threads = 0;          //!< for the parallel passes; 0 = all cores
    bool face_bounds = true;  //!< fill OneSided::face_upper (one double per face of S)
    //! Subdivision levels after which a sub-triangle is kept as it is (its bound still counts
    //! in `upper`). 40 halvings shrink a triangle below 1e-12 of its size.
    int max_depth = 40;
    //! Pending sub-triangles (128 bytes each) above which refinement stops, so that memory
    //! stays bounded whatever the input; 0 = max(65536, (faces of S + faces of S') / 2), about
    //! 72 bytes per input triangle with the heap. Either limit leaves `converged` false.
    std::size_t max_pending = 0;
    //! The adjacency of S' (shared_adjacency of a comparison), or null to build one for the
    //! call and free it on return; the face sides are always the call's own. \pre null or
    //! built from S'.
    const MeshAdjacency* adjacency = nullptr;
};

//! \brief One direction h(S, S') = max over points p of the surface S of d(p, S').
struct OneSided
{
    double lower = 0;  //!< the largest exact d(p, S') of a point p of S evaluated: lower <= h
    double upper = 0;  //!< proven h <= upper; upper − lower <= tolerance when `converged`
    std::size_t subdivisions = 0;   //!< sub-triangles split in four
    std::size_t exact_queries = 0;  //!< BVH closest-point queries made (vertices included
                                    //!< when no vertex_pairs were given)
    std::size_t peak_heap = 0;      //!< largest number of pending sub-triangles
    //! false when Settings::max_depth or Settings::max_pending stopped the refinement: the
    //! bounds still hold, but upper − lower may exceed the tolerance.
    bool converged = true;
    //! Per face of S (when Settings::face_bounds): an upper bound of max over the face of
    //! d(p, S'). Where that is at most lower + tolerance it is the first bound found that
    //! small (the face was not examined further), so it says "not above the maximum" only.
    std::vector<double> face_upper;
};

//! \brief Bounded-error one-sided Hausdorff distance from the surface of `s` to the surface
//! indexed by `other_index`.
//!
//! Distances are in mesh units. The maximum is over every point of every face of `s`,
//! degenerate (zero-area) faces included; unreferenced vertices of `s` are not on its surface
//! and are ignored. Non-manifold and inconsistently oriented inputs are used as they are: the
//! adjacency of S' only steers searches, and the projection bound checks its own premises.
//! The result depends only on the inputs and `tolerance`, not on the thread count.
//!
//! Algorithm (best-first subdivision after Tang et al. 2009, §4, with a second bound):
//! \code
//!   convex bound: d(x, T') is convex in x, so for a triangle T = (v0, v1, v2), a face T' of S'
//!       max_{x in T} d(x, S') <= max_{x in T} d(x, T') = max_i d(v_i, T')
//!       uc(T) = min over T' in C(T) of max_i d(v_i, T')   C(T): the faces known for T's corners
//!   projection bound up(T): S' projected along T's normal covers T; the largest height of S'
//!       over T's plane (meshdiff/projection_bound.h). Tight for a coarse T over a fine S', where
//!       uc needs T about as small as the faces of S'.
//!   u(T) = uc(T) if that is <= lower + tol, else min(uc(T), up(T))
//!
//!   (d, f) of each vertex of S; lower = max of those d that are exact
//!   heap = faces T with u(T) > lower + tol, largest u first (the rest are leaves)
//!   while heap.top().u > lower + tol:
//!       T = pop(); split T at its edge midpoints m into four children
//!       for each m: (d, f) = best of d(m, T') over C(T), then a descent to nearer faces
//!                   if d > lower: (d, f) = exact closest point of S' (search radius d)
//!                                  lower = max(lower, d)
//!       for each child c: if u(c) > lower + tol: push(c) else it is a leaf
//!   upper = max(lower, u of every leaf, u of what is left in the heap)
//! \endcode
//! A point's (d, f) always has d = d(point, f) for a real face f, so it bounds d(point, S')
//! from above; it is made exact whenever it could raise `lower`. Termination: u(T) tends to
//! the largest corner distance as T shrinks, and each corner distance is exact or <= lower.
//! Memory: only pending sub-triangles are stored (16 bytes per face still above
//! lower + tol, 128 per pending sub-triangle), plus 16 bytes per vertex of S and the
//! adjacency of S' (24 bytes per face; freed on return unless Settings::adjacency gave it).
//!
//! The vertices of S come from `vertex_pairs` when given. Otherwise they are visited along a
//! Morton curve, each starting a descent over S' from the face found for the vertex before
//! it; every 64th is queried exactly first, and the others only when the descent's distance
//! exceeds the lower bound (in chunks of 4096 with their own running bound, so the result is
//! the same at any thread count). A vertex that cannot raise `lower` needs no exact distance:
//! any face near it serves the bounds. That costs a fraction of all-exact pairs and 16
//! instead of 64 bytes per vertex.
//!
//! \param s the surface S the maximum runs over.
//! \param other_index BVH of S'.
//! \param vertex_pairs closest point on S' of every vertex of s (Comparison::pairs()), or
//!        empty to find them as above.
//! \pre vertex_pairs is empty or has s.n_vertices() entries; s and S' pass check_mesh and have
//!      faces.
//! \throw InvalidInputError when the sizes disagree, a referenced vertex has no pair or the
//!        tolerance is not positive; Cancelled when `progress` asks for it.
//! \note Where neither bound is tight (S' folded or with holes under a coarse T, a T steep
//!       to S') the refinement falls back to plain subdivision and costs more.
OneSided one_sided(const TriangleMesh& s, const TriangleBvh& other_index,
                   std::span<const ClosestPoint> vertex_pairs, const Settings& settings,
                   Progress& progress = Progress::none());

//! \brief The same with an index of `other` of its own (MortonBvh, built in a fraction of a
//! TriangleBvh's time and memory) and the vertices of `s` located as above: for a direction
//! for which nothing else needs a shared index of S'.
//! \pre s and other pass check_mesh and have faces.
//! \throw InvalidInputError, Cancelled
OneSided one_sided(const TriangleMesh& s, const TriangleMesh& other, const Settings& settings,
                   Progress& progress = Progress::none());

//! \brief Both directions and the symmetric distance of a comparison.
struct Result
{
    OneSided base_to_other;      //!< h(S, S'); face_upper has one value per BASE face
    OneSided other_to_base;      //!< h(S', S); face_upper is empty
    double symmetric_lower = 0;  //!< max of the two lowers
    double symmetric_upper = 0;  //!< max of the two uppers
    double tolerance = 0;        //!< the absolute tolerance used (mesh units)
};

//! \brief h(S, S'), h(S', S) and their maximum, with `relative_tolerance` times BASE's
//! bounding-box diagonal (OTHER's where BASE's is 0) as the absolute tolerance of both
//! directions, at the comparison's thread count. base_to_other uses the shared OTHER index and
//! BASE vertex pairs (which metric.distance needs too); other_to_base builds its own light
//! index of BASE and locates OTHER's vertices itself, so the comparison's BASE index and
//! reversed pairs are never built for it.
//! \pre relative_tolerance > 0 and finite.
//! \throw InvalidInputError, Cancelled
Result compute(const Comparison& cmp, double relative_tolerance,
               Progress& progress = Progress::none());

}  // namespace meshdiff::hausdorff

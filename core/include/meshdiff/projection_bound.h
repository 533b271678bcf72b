// SPDX-License-Identifier: MIT
// A second upper bound of max over a triangle of the distance to a mesh, by projecting the mesh
// onto the triangle's plane: tight where a coarse triangle lies over many small faces, which is
// where the convexity bound of Tang et al. (2009) needs many subdivisions. In core (with the
// other spatial queries) because metric.hausdorff and simplifier.envelope both use it, and no
// plugin links another plugin's code.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/mesh_adjacency.h"

namespace meshdiff {

//! \brief Working memory of projection_bound (about 35 KiB), reused across calls so that a call
//! allocates nothing. One per thread.
class MESHDIFF_CORE_API ProjectionScratch
{
public:
    ProjectionScratch();
    ~ProjectionScratch();
    ProjectionScratch(const ProjectionScratch&) = delete;
    ProjectionScratch& operator=(const ProjectionScratch&) = delete;

    struct Impl;
    std::unique_ptr<Impl> impl;
};

//! \brief Upper bound of max over x in triangle T = (a, b, c) of d(x, S'), or +inf when none is
//! found, by projection along T's normal n.
//!
//! If a set P of faces of S' (with their orientation, a 2-chain) projects onto T's plane so that
//! its boundary ∂P misses T and winds around T's centroid w != 0 times, then every x of T lies
//! below or above some face F of P (the winding number of ∂P around x is the signed number of
//! faces over x, and it is constant on T). The point of F on the normal line through x is a
//! point of S' at distance |t_F(x)|, and t_F is linear over F's projection, so
//! \code
//!   max_{x in T} d(x, S') <= max over F in P of max over proj(F) ∩ T of |t_F|
//! \endcode
//! evaluated at the corners of proj(F) ∩ T (Sutherland–Hodgman clipping), or at F's corners when
//! that is already <= `enough`.
//! \code
//!   P = faces reached breadth-first across edges from `seeds` whose projection meets T;
//!       a face reached across an edge gets the coefficient (±1) that cancels that edge
//!   ∂P = edges of P whose face across is not in P: each must miss T (known when that face
//!        was tested and misses T, tested directly on a boundary of S')
//!   certified iff ∂P misses T, no edge of P is non-manifold, every edge shared inside P
//!        cancels (P is orientable there), and the winding number of ∂P around T's centre != 0
//! \endcode
//! So nothing is assumed of S' (manifold, orientation, closedness) for the bound to hold.
//! It exceeds the true maximum by about 1/cos of the angle between T and S', so it
//! complements, not replaces, the convexity bound near the maximum.
//!
//! \param other S'. \param sides FaceSides of other.
//! \param seeds faces of S' near T (the faces known for its corners); no_face entries are skipped.
//! \param enough bounds at or below this are good enough (skips the clipping of such faces).
//! \param cap give up (return +inf) as soon as the bound reaches `cap`.
//! \pre `sides` were built from `other`.
//! \note T of (nearly) zero area (twice its area below 1e-12 of its longest edge squared) and
//!       too large patches (over 192 faces) return +inf.
MESHDIFF_CORE_API double projection_bound(const TriangleMesh& other, const FaceSides& sides,
                                          const Vec3& a, const Vec3& b, const Vec3& c,
                                          const std::array<std::uint32_t, 3>& seeds, double enough,
                                          double cap, ProjectionScratch& scratch);

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// A light closest-point index for a mesh that only needs a few thousand exact queries with a
// good search radius: the reverse direction of the Hausdorff distance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "meshdiff/mesh.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"

namespace meshdiff::hausdorff {

//! 63-bit Morton (Z-order) code of p in the box [lo, hi] (21 bits per axis): sorting by it
//! puts points near each other in space mostly near each other in the order.
std::uint64_t morton_code(const Vec3& p, const Vec3& lo, const Vec3& hi);

//! \brief Bounding volume hierarchy over faces sorted along a Morton curve (a linear BVH,
//! Lauterbach et al., "Fast BVH construction on GPUs", 2009), as an implicit complete binary
//! tree: leaves of 4 consecutive faces, node i's children 2i+1 and 2i+2, so it stores only
//! the face order (4 bytes per face) and one float box per node (about 12 to 24 bytes per face).
//!
//! Built in one sort and one pass, several times faster than core's SAH TriangleBvh, at the
//! price of looser boxes: the right index where core's would be built for a few queries only.
//! Boxes are rounded outwards to float, so the queries are exact: the same closest distance
//! as TriangleBvh::closest (ties between faces may go to another face). Deterministic.
//! \pre the mesh outlives the index, passes check_mesh and has faces.
class MortonBvh
{
public:
    explicit MortonBvh(const TriangleMesh& mesh);

    //! Closest point of the mesh (closest_point_on_triangle), or face == no_face when no face
    //! is within max_distance.
    ClosestPoint closest(const Vec3& p,
                         double max_distance = std::numeric_limits<double>::infinity()) const;
    std::size_t memory_bytes() const;

private:
    struct Box
    {
        float lo[3], hi[3];
    };
    const TriangleMesh* mesh_;
    std::vector<std::uint32_t> order_;  // faces in Morton order of their box centres
    std::vector<Box> nodes_;            // heap layout; the last `leaves_` are the leaves
    std::size_t leaves_ = 0;            // a power of two
};

}  // namespace meshdiff::hausdorff

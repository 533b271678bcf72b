// SPDX-License-Identifier: MIT
// The closest point of a triangle mesh to a query point, and the exact closest point of one
// triangle.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/vec3.h"

namespace meshdiff {

constexpr std::uint32_t no_face = std::numeric_limits<std::uint32_t>::max();

//! \brief The closest point of a triangle mesh to a query point.
//! 40 bytes: the point itself is not stored (a 1M-vertex comparison keeps 1M of these), it is
//! Σ bary[i] · corner i of `face`, see point().
struct ClosestPoint
{
    double distance = std::numeric_limits<double>::infinity();  //!< |query - point|, mesh units
    std::uint32_t face = no_face;         //!< face the point lies on (no_face: none found)
    std::array<double, 3> bary{1, 0, 0};  //!< the point = Σ bary[i] · corner i of `face`
    //! The closest point, from the corners of `face`: exact at a corner, within rounding of
    //! the point the distance was measured to elsewhere.
    Vec3 point(const Vec3& a, const Vec3& b, const Vec3& c) const
    {
        return bary[0] * a + bary[1] * b + bary[2] * c;
    }
    //! The closest point on `mesh`, the mesh that was queried. \pre face is a face of mesh.
    Vec3 point(const TriangleMesh& mesh) const
    {
        const Face& f = mesh.faces[face];
        return point(mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]]);
    }
};

static_assert(sizeof(ClosestPoint) == 40 && std::is_aggregate_v<ClosestPoint> &&
              std::is_trivially_copyable_v<ClosestPoint> &&
              std::is_trivially_destructible_v<ClosestPoint>);

//! Closest points of many queries, owned. Interfaces pass them as std::span<const ClosestPoint>,
//! so that how core stores its own (uninitialised until filled in parallel) is no part of the
//! plugin ABI.
using ClosestPoints = std::vector<ClosestPoint>;

//! \brief Exact closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection,
//! §5.1.5), with barycentric coordinates. Zero-area and needle triangles are handled by falling
//! back to the closest of the three edges, so the answer is never NaN.
MESHDIFF_CORE_API ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a,
                                                         const Vec3& b, const Vec3& c);

}  // namespace meshdiff

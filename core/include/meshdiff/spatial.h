// SPDX-License-Identifier: MIT
// Spatial queries: exact closest points on a triangle mesh (BVH) and point-set kd-trees.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"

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

//! \brief std::allocator whose argument-less construct() leaves the element as the allocation
//! made it, so a vector of n elements is not written once, on one thread, before the parallel
//! loop that fills it: each page is first touched (and cleared by the kernel) on the thread
//! that computes its elements. On a 515k-query run that is 33 MB less written serially.
//! \pre T is an implicit-lifetime type, and whoever sizes a vector with it assigns every
//! element before reading it (vector(n, value) and resize(n, value) still initialise).
template <class T>
struct UninitializedAllocator : std::allocator<T>
{
    template <class U>
    struct rebind
    {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept
    {
    }
    template <class U>
    void construct(U*) noexcept
    {
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

static_assert(sizeof(ClosestPoint) == 40 && std::is_aggregate_v<ClosestPoint> &&
              std::is_trivially_copyable_v<ClosestPoint> &&
              std::is_trivially_destructible_v<ClosestPoint>);

//! Closest points of many queries (comparison pairs): filled in parallel, see
//! UninitializedAllocator.
using ClosestPoints = std::vector<ClosestPoint, UninitializedAllocator<ClosestPoint>>;

//! \brief Exact closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection,
//! §5.1.5), with barycentric coordinates. Zero-area and needle triangles are handled by falling
//! back to the closest of the three edges, so the answer is never NaN.
MESHDIFF_CORE_API ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a,
                                                         const Vec3& b, const Vec3& c);

//! \brief Bounding volume hierarchy over the triangles of a mesh for exact closest-point queries.
//!
//! Built once (binned surface-area heuristic over triangle centroids, leaves of up to `leaf_size`
//! triangles), then collapsed into 4-wide nodes whose four float child boxes (rounded outward,
//! so they contain the exact triangles) are tested with one SSE instruction per bound. A query
//! visits the nearest child first and prunes boxes farther than the best distance so far plus a
//! margin that covers float rounding, so its answer is the exact double-precision closest point
//! and depends only on the mesh and the query point — never on the thread that runs it, the
//! hint or the visiting order. Ties between faces at the same distance go to the lowest face
//! index.
//! \pre the mesh outlives the index and passes check_mesh.
class MESHDIFF_CORE_API TriangleBvh
{
public:
    //! Builds the index on up to `threads` threads (0 = all cores); the tree is the same at
    //! any thread count. `leaf_size` (1-7) is the most faces per leaf: smaller leaves answer
    //! queries faster (about 10% at 2 than at 4, on 515k queries into 100k faces) for a tree
    //! that is larger and slower to build (+30% at 2); 4 suits a tree queried about as often as
    //! it has faces or less. Answers do not depend on it.
    //! \throw InvalidInputError when the mesh has no faces or 2^29 or more, or leaf_size is
    //! outside 1-7.
    explicit TriangleBvh(const TriangleMesh& mesh, int threads = 0, int leaf_size = 4);
    ~TriangleBvh();
    TriangleBvh(TriangleBvh&&) noexcept;
    TriangleBvh& operator=(TriangleBvh&&) noexcept;

    //! Closest point of the whole mesh; `face == no_face` if nothing is within max_distance.
    ClosestPoint closest(const Vec3& p,
                         double max_distance = std::numeric_limits<double>::infinity()) const;
    //! Closest point of the whole mesh, with `hint` (a face, or no_face) tested first: a face
    //! near the answer (the previous query's, for neighbouring queries) bounds the search from
    //! the start. The answer is the same as closest(p) whatever the hint.
    //! \throw InvalidInputError when hint is neither no_face nor a face of the mesh.
    ClosestPoint closest_from(const Vec3& p, std::uint32_t hint) const;
    //! Closest point among the faces for which `accept(face)` is true.
    ClosestPoint closest_if(const Vec3& p, const std::function<bool(std::uint32_t)>& accept,
                            double max_distance = std::numeric_limits<double>::infinity()) const;
    //! Closest points of many queries, in parallel (0 threads = all cores).
    //! \throw Cancelled when progress asks for it.
    ClosestPoints closest_all(const std::vector<Vec3>& points, int threads,
                              Progress& progress = Progress::none()) const;

    const TriangleMesh& mesh() const { return *mesh_; }
    //! Bytes held by the index itself (not the mesh).
    std::size_t memory_bytes() const;

private:
    struct Node;
    struct BinaryNode;
    std::uint32_t collapse(const std::vector<BinaryNode>& binary, std::uint32_t node);
    template <class Accept>
    ClosestPoint query(const Vec3& p, double max_distance, const Accept& accept,
                       std::uint32_t hint) const;
    //! A face in leaf order: its corners (one load fewer per test) and its index, whose top
    //! bit says the triangle is regular (neither zero-area nor thin: see spatial.cpp).
    struct LeafFace
    {
        Face v;
        std::uint32_t face;
    };
    const TriangleMesh* mesh_;
    std::vector<Node> nodes_;
    std::vector<LeafFace> leaf_faces_;
    double magnitude_ = 0;  //!< largest |coordinate| of a face corner: the scale of float rounding
};

//! \brief k-d tree over a point set (nanoflann) for nearest and radius queries.
//! \pre the points outlive the tree.
class MESHDIFF_CORE_API PointKdTree
{
public:
    explicit PointKdTree(const std::vector<Vec3>& points);
    ~PointKdTree();
    PointKdTree(PointKdTree&&) noexcept;
    //! Index of the nearest point (deterministic for a given point set). \pre at least one point.
    std::uint32_t nearest(const Vec3& p) const;
    //! Indices of the points within `radius` of p (inclusive), ascending.
    std::vector<std::uint32_t> within(const Vec3& p, double radius) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// Exact closest points on a triangle mesh: a 4-wide bounding volume hierarchy.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "meshdiff/closest_point.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"

namespace meshdiff {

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
    //! \note No library code calls it (closest_all seeds each query from the previous one
    //! internally); it stays public because bench/embree_peer.cpp and the tests seed single
    //! queries with a hint, and the tests use it to check that no hint changes the answer.
    //! \throw InvalidInputError when hint is neither no_face nor a face of the mesh.
    ClosestPoint closest_from(const Vec3& p, std::uint32_t hint) const;
    //! Closest point among the faces for which `accept(face)` is true.
    ClosestPoint closest_if(const Vec3& p, const std::function<bool(std::uint32_t)>& accept,
                            double max_distance = std::numeric_limits<double>::infinity()) const;
    //! Closest points of many queries, in parallel (0 threads = all cores): out[i] for
    //! points[i]. Every element of `out` is assigned, so it may be uninitialised storage.
    //! \pre out.size() == points.size(). \throw Cancelled when progress asks for it.
    void closest_all(std::span<const Vec3> points, std::span<ClosestPoint> out, int threads,
                     Progress& progress = Progress::none()) const;
    //! The same into a new vector.
    ClosestPoints closest_all(std::span<const Vec3> points, int threads,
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
    //! bit says the triangle is regular (neither zero-area nor thin: see triangle_bvh.cpp).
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

}  // namespace meshdiff

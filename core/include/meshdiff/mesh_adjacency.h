// SPDX-License-Identifier: MIT
// The one static adjacency of a triangle mesh that core offers every plugin: vertex -> faces in
// CSR form with boundary and non-manifold marks per vertex (MeshAdjacency), and the face across
// each side of every face (FaceSides). MeshAdjacency is built once per mesh of a comparison
// through the Comparison's cache (shared_adjacency), so that metric.hausdorff, metric.distance
// and the three curvature metrics of one run share one build.
//
// Adjacencies that stay private, and why (issue 14): metric.topology keeps its own star because
// it marks fan roots in it in place during its one counting sweep and pairs the two half-edges
// of a collapsed face, as its definitions (DESIGN §3) count them; the simplifiers keep their
// editable meshes (quadric's corner lists, bounded_common's dynamic mesh), which collapses
// change, where this one is immutable.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "meshdiff/closest_point.h"
#include "meshdiff/export.h"
#include "meshdiff/mesh.h"

namespace meshdiff {

class Comparison;

//! \brief Per-vertex marks of MeshAdjacency::vertex_marks (an OR of these bits).
enum class VertexMark : std::uint8_t {
    Boundary = 1,     //!< on an edge with exactly one face
    NonManifold = 2,  //!< on an edge with three or more faces, or its faces form several fans
};

//! \brief Neighbours in a triangle mesh, as they are (non-manifold and inconsistently oriented
//! meshes included): 12 bytes per face for the stars, plus 5 per vertex. Immutable once built
//! (the marks are made on first use); safe to read from any number of threads.
//!
//! Edges and marks: an edge is a pair of distinct vertices of a face. For the vertex marks,
//! faces with a repeated corner index (collapsed) have no edges and join no fan, which are the
//! definitions of the curvature metrics' vertex flags (paper §3.2). FaceSides instead counts
//! every face that holds both ends of an edge, collapsed ones included.
//!
//! \note Holds a reference to the mesh, which must outlive it.
class MESHDIFF_CORE_API MeshAdjacency
{
public:
    //! \param threads for the pass of vertex_marks() (0 = all cores); the result does not
    //!        depend on it.
    //! \throw InvalidInputError when a face uses a vertex that does not exist, or the mesh has
    //!        2^32 / 3 faces or more (32-bit star offsets).
    explicit MeshAdjacency(const TriangleMesh& mesh, int threads = 0);
    //! A temporary mesh would dangle.
    explicit MeshAdjacency(TriangleMesh&&, int = 0) = delete;

    const TriangleMesh& mesh() const { return *mesh_; }

    //! The faces that use vertex v, in increasing order; a face that repeats v (collapsed) is
    //! listed once per corner. \pre v < mesh().n_vertices().
    std::span<const std::uint32_t> faces_of(std::size_t v) const
    {
        return {ring_faces_.data() + ring_offsets_[v], ring_faces_.data() + ring_offsets_[v + 1]};
    }
    //! Per vertex: an OR of VertexMark bits (0 for an unreferenced vertex). Built on the first
    //! call (thread-safe).
    std::span<const std::uint8_t> vertex_marks() const;
    //! \return whether face f has a repeated corner index. \pre f < mesh().n_faces().
    bool face_collapsed(std::size_t f) const
    {
        const Face& t = mesh_->faces[f];
        return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
    }
    //! Bytes held (not the mesh), counting what was built so far.
    std::size_t memory_bytes() const;

private:
    const TriangleMesh* mesh_;
    int threads_;
    std::vector<std::uint32_t> ring_offsets_;  // faces_of(v) = ring_faces_[offsets[v], [v + 1])
    std::vector<std::uint32_t> ring_faces_;
    mutable std::once_flag marks_once_;
    mutable std::vector<std::uint8_t> marks_;
};

//! \brief The faces across each side of every face: sides[f][k] is the other face on the edge
//! from corner k to corner k + 1 of face f; no_face on a boundary edge, `many` where the edge has
//! three or more faces or is degenerate (both ends the same vertex). Every face that holds both
//! ends counts, collapsed ones included, so that a user (the projection bound of
//! metric.hausdorff and simplifier.envelope) never takes an edge for a two-face one when a third
//! face touches it. 12 bytes per face, apart from MeshAdjacency so that its users build and free it
//! while the stars stay shared (metric.hausdorff frees it after each direction).
class MESHDIFF_CORE_API FaceSides
{
public:
    //! \param threads 0 = all cores; the result does not depend on it.
    explicit FaceSides(const MeshAdjacency& adjacency, int threads = 0);
    const std::array<std::uint32_t, 3>& operator[](std::size_t f) const { return sides_[f]; }
    std::size_t size() const { return sides_.size(); }
    std::size_t memory_bytes() const { return sides_.capacity() * sizeof(sides_[0]); }
    static constexpr std::uint32_t many = 0xfffffffeu;

private:
    std::vector<std::array<std::uint32_t, 3>> sides_;
};

//! \brief Calls fn(w, halves, n) for every edge (v, w) of the non-collapsed faces of v, in
//! increasing w: halves[0 .. n) are (w << 32 | face) of its n faces in increasing face order
//! (n = 1 boundary, 2 two-face, more non-manifold). `scratch` is reused between calls.
template <class Fn>
void for_each_edge_of(const MeshAdjacency& adjacency, std::uint32_t v,
                      std::vector<std::uint64_t>& scratch, Fn&& fn)
{
    scratch.clear();
    for (std::uint32_t f : adjacency.faces_of(v)) {
        if (adjacency.face_collapsed(f)) {
            continue;
        }
        // A non-collapsed face uses v once: its two edges through v.
        const Face& t = adjacency.mesh().faces[f];
        const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        scratch.push_back(std::uint64_t{t[(k + 1) % 3]} << 32 | f);
        scratch.push_back(std::uint64_t{t[(k + 2) % 3]} << 32 | f);
    }
    if (scratch.size() > 48) {
        std::sort(scratch.begin(), scratch.end());
    } else {
        // A vertex has a handful of edges: insertion sort.
        for (std::size_t i = 1; i < scratch.size(); ++i) {
            const std::uint64_t h = scratch[i];
            std::size_t j = i;
            while (j > 0 && scratch[j - 1] > h) {
                scratch[j] = scratch[j - 1];
                --j;
            }
            scratch[j] = h;
        }
    }
    for (std::size_t i = 0; i < scratch.size();) {
        const std::uint64_t w = scratch[i] >> 32;
        std::size_t j = i + 1;
        while (j < scratch.size() && (scratch[j] >> 32) == w) {
            ++j;
        }
        fn(static_cast<std::uint32_t>(w), scratch.data() + i, j - i);
        i = j;
    }
}

//! \brief The adjacency of `mesh` (base() or other() of `cmp`), built at most once per
//! comparison on cmp.threads() threads and shared by every metric of both directions.
//! \throw as the MeshAdjacency constructor.
MESHDIFF_CORE_API std::shared_ptr<const MeshAdjacency> shared_adjacency(const Comparison& cmp,
                                                                        const TriangleMesh& mesh);

//! The Comparison::cached key of shared_adjacency(): a metric that uses it declares it
//! (MetricContributions::cached_keys) so that the engine frees it after its last user.
MESHDIFF_CORE_API const std::string& adjacency_cache_key();

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// metric.topology: the topology counts of a mesh (DESIGN §3, MeshSummary of §4).
#pragma once

#include <cstddef>

#include "meshdiff/mesh.h"

namespace meshdiff::topology {

//! \brief Topology of an indexed triangle mesh, taken as it is (no welding, no repair).
struct TopologyCounts
{
    std::size_t vertices = 0;  //!< all vertices, referenced or not
    std::size_t faces = 0;
    std::size_t edges = 0;           //!< distinct undirected edges
    std::size_t components = 0;      //!< connected components (faces joined by vertices)
    std::size_t boundary_edges = 0;  //!< edges with exactly one face
    std::size_t boundary_loops = 0;  //!< connected components of the boundary edges
    long euler_characteristic = 0;   //!< V − E + F over referenced vertices
    //! Σ over closed components (no boundary or non-manifold edge) of (2 − χ_c)/2, with
    //! non-manifold vertices split into their fans first (cow.off: a pinch, genus 0 once split).
    long genus = 0;
    std::size_t closed_components = 0;   //!< components that count towards `genus`
    std::size_t non_manifold_edges = 0;  //!< edges with more than two faces
    //! vertices whose faces form more than one fan, or on a non-manifold edge
    std::size_t non_manifold_vertices = 0;
    std::size_t degenerate_faces = 0;  //!< repeated corner or (numerically) zero area
    std::size_t unreferenced_vertices = 0;
    std::size_t inconsistent_edges = 0;  //!< two-face edges walked in the same direction
};

//! \brief Counts everything in one pass over the vertex stars (the faces of each vertex):
//! O(V + F) time for bounded vertex degree (O(d log d) at a vertex with over 24 faces), about
//! 24 bytes per face of temporary memory (a closed mesh has V ~ F/2).
//! \param threads as for parallel_for (0 = all cores); the counts are the same at any value.
//! \pre every face index is a vertex of `mesh`.
//! \throw InvalidInputError for 2^31 faces or more, or a vertex with more than 2^29 faces.
TopologyCounts count_topology(const TriangleMesh& mesh, int threads = 1);

}  // namespace meshdiff::topology

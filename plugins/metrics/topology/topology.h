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

//! Counts everything in one pass over sorted half-edges: O(F log F).
TopologyCounts count_topology(const TriangleMesh& mesh);

}  // namespace meshdiff::topology

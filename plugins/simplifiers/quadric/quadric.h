// SPDX-License-Identifier: MIT
// simplifier.quadric: Garland–Heckbert quadric error edge collapse [Garland & Heckbert 1997,
// "Surface Simplification Using Quadric Error Metrics", SIGGRAPH], with an optional memoryless
// variant after [Lindstrom & Turk 1998, "Fast and Memory Efficient Polygonal Simplification"].
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::quadric {

//! Where the vertex of a collapsed edge goes, and which quadric decides it.
enum class Placement {
    //! The point minimising the summed quadric of both endpoints (GH §4, solve A x = −b); when
    //! the 3×3 system is ill-conditioned, or the minimiser lies farther from the edge's midpoint
    //! than the edge is long, the best of the two endpoints and the midpoint. An endpoint wins
    //! when its error is within 1e-12·|edge|²·W of the minimiser's, so exact corners stay exact.
    Optimal,
    //! As Optimal, but every vertex quadric is rebuilt after each collapse from the planes of
    //! the faces around it *now* (the memoryless idea of Lindstrom–Turk 1998; their volume and
    //! shape terms are not used). Boundary constraint planes are still accumulated.
    Memoryless,
    //! The better of the two endpoints (a subset placement: output vertices are input vertices).
    Endpoints
};

//! In which order collapses are tried.
enum class Schedule {
    //! Batched passes (after meshoptimizer's schedule): each pass evaluates every edge once,
    //! sorts the collapses by cost and does them greedily in that order, skipping any edge with
    //! an endpoint that survived a collapse of this pass, until the pass's goal; then repeats.
    Passes,
    //! The textbook GH order: always the globally cheapest collapse next (indexed binary heap
    //! over vertices, lazy updates, the collapsed vertex's 2-ring evaluated again).
    Heap
};

//! \brief Settings of one run; the plugin's ParamSpecs map onto these one to one (but threads).
struct Settings
{
    Placement placement = Placement::Optimal;
    Schedule schedule = Schedule::Passes;
    //! Weight each face plane by the face's area (GH §6.1); false weights every plane by 1.
    bool area_weighted = true;
    //! Weight of the constraint plane through each boundary edge, perpendicular to its face
    //! (GH §6.2), times the squared edge length when area_weighted. \pre >= 0.
    double boundary_weight = 100;
    //! Never move or remove a boundary vertex.
    bool preserve_boundary = false;
    //! A collapse is rejected when a surviving face's normal turns by more than this (degrees),
    //! against its normal before the collapse and against the normal of the input face it
    //! started as (so small turns cannot add up); 90 only stops flips. \pre in (0, 180].
    double max_normal_change_deg = 60;
    //! A collapse is rejected when it makes a face with quality 4√3·area / Σ edge² (1 for an
    //! equilateral triangle, 0 for a degenerate one) below this, unless that face was already
    //! worse before. \pre in [0, 1).
    double min_triangle_quality = 0.001;
    //! Threads of the passes schedule's edge evaluation (0 = all cores); the result does not
    //! depend on it.
    int threads = 0;
};

//! \brief Simplifies `input` by quadric error edge collapses until `target` is met.
//!
//! Algorithm (GH 1997 §4–§6):
//!   1. Faces with a repeated vertex index are dropped; per-vertex quadrics are the summed
//!      (area-weighted) planes of the incident faces plus the boundary constraint planes.
//!      Vertices on an edge with more than two faces, and vertices whose faces form more than
//!      one fan, are locked (never moved or removed), so non-manifold input gives a result.
//!   2. Schedule::Passes (default), after meshoptimizer's simplifier [Kapoulkine, meshoptimizer
//!      0.18, simplifier.cpp]: each pass evaluates every live edge once (in parallel, over fixed
//!      blocks of faces), sorts the collapses into bins of cost (the float cost's exponent and top
//!      3 mantissa bits, after meshoptimizer's sortEdgeCollapses, which keeps 4: costs within 1/8
//!      share a bin, which keeps face order, so a pass sweeps memory) and tries them in that order,
//!      each evaluated again exactly; an edge with an end that survived a collapse of this pass is
//!      skipped (its cost is stale), and the pass ends when the target is met, or at the first
//!      collapse costing more than 1.5x the cost of the goal-th cheapest one (goal = the collapses
//!      still needed) once it has done a sixth of the goal. Passes repeat until the target is met
//!      or a pass does nothing; dead faces and vertices are compacted away (order kept) once a
//!      quarter of the faces died. About 7 passes take 1M faces to 100k; the work falls
//!      geometrically and the dense, sorted arrays are far kinder to the cache than a heap's 2-ring
//!      updates: ~3x faster than Schedule::Heap on one thread, with the same checks and placement.
//!      The measured Hausdorff distance is larger (2.8e-4 against 1.9e-4 on a smooth 1M-face
//!      isosurface to 100k faces, 1.5x): the collapses are not strictly cheapest first, which shows
//!      on the few worst spots (the quadric errors themselves are not larger). The strict order is
//!      what costs: the heap evaluates the survivor's 2-ring again after every collapse (dozens of
//!      edge evaluations and heap moves, each a cache miss), while a pass evaluates each edge once,
//!      in face order.
//!      Schedule::Heap: every vertex keeps its cheapest edge; an indexed binary heap over
//!      vertices orders them (GH's strict order). Costs are checked again when popped (lazy
//!      update), and after each collapse the survivor's ring and the ring's rings are evaluated
//!      again.
//!   3. A collapse is done only if it keeps the link condition (the endpoints' common
//!      neighbours are exactly the opposite corners of the edge's faces), does not join two
//!      boundary vertices through an interior edge, leaves the survivor at least 3 neighbours
//!      (2 on a boundary, so a tetrahedron or a lone triangle is never collapsed), turns no face
//!      by more than max_normal_change_deg and makes no needle below min_triangle_quality.
//!      Otherwise (heap) the vertex's next cheapest valid edge is queued, or the vertex waits
//!      until its neighbourhood changes; (passes) the next candidate is tried.
//!   4. Stops when the live face count is at most the face target (FaceCount, Ratio), or when
//!      no collapse with E(p) <= target.value is left (MaxError), or when nothing can collapse.
//!
//! Collapses are ordered by Q(p), GH's summed (area-)weighted squared plane distance: Q the
//! summed plane quadric of the two endpoints (all input planes merged into them so far; the
//! current ones when memoryless). The error of a collapse is E(p) = sqrt(Q(p) / W), W the summed
//! plane weights: the weighted RMS distance from p to those planes, in mesh units. A MaxError
//! target never does a collapse with E(p) > target.value and stops when none is left.
//!
//! \return the mesh (alive faces in input order, referenced vertices in input order, compacted;
//!         normals, colours and fields are not carried over); vertex_origin[i] = the input vertex
//!         that survived every collapse into output vertex i; reported_error = the largest E(p)
//!         of the accepted collapses (0 when none); warnings when the target is not reached
//!         (saying what was reached), faces were dropped or vertices locked; scalars
//!         "collapses", "locked_vertices", "dropped_faces". Deterministic: the same result at
//!         any thread count (only the passes' edge evaluation runs in parallel).
//! \pre check_mesh(input) passes (the function checks and throws otherwise).
//! \throw InvalidInputError for an invalid or empty mesh, ParamError for settings out of range,
//!        Cancelled when progress requests it.
//! \note reported_error is an estimate, not a bound: the measured Hausdorff distance to the
//!       input is typically a few times larger, because the planes are averaged.
SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress = Progress::none());

}  // namespace meshdiff::quadric

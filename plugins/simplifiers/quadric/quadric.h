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

//! \brief Settings of one run; the plugin's ParamSpecs map onto these one to one.
struct Settings
{
    Placement placement = Placement::Optimal;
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
};

//! \brief Simplifies `input` by quadric error edge collapses until `target` is met.
//!
//! Algorithm (GH 1997 §4–§6):
//!   1. Faces with a repeated vertex index are dropped; per-vertex quadrics are the summed
//!      (area-weighted) planes of the incident faces plus the boundary constraint planes.
//!      Vertices on an edge with more than two faces, and vertices whose faces form more than
//!      one fan, are locked (never moved or removed), so non-manifold input gives a result.
//!   2. Every vertex keeps its cheapest edge; an indexed binary heap over vertices orders them.
//!      Costs are checked again when popped (lazy update).
//!   3. A popped collapse is done only if it keeps the link condition (the endpoints' common
//!      neighbours are exactly the opposite corners of the edge's faces), does not join two
//!      boundary vertices through an interior edge, leaves the survivor at least 3 neighbours
//!      (2 on a boundary, so a tetrahedron or a lone triangle is never collapsed), turns no face
//!      by more than max_normal_change_deg and makes no needle below min_triangle_quality.
//!      Otherwise the vertex's next cheapest valid edge is queued, or the vertex waits until its
//!      neighbourhood changes.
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
//!         "collapses", "locked_vertices", "dropped_faces". Deterministic; single-threaded.
//! \pre check_mesh(input) passes (the function checks and throws otherwise).
//! \throw InvalidInputError for an invalid or empty mesh, ParamError for settings out of range,
//!        Cancelled when progress requests it.
//! \note reported_error is an estimate, not a bound: the measured Hausdorff distance to the
//!       input is typically a few times larger, because the planes are averaged.
SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress = Progress::none());

}  // namespace meshdiff::quadric

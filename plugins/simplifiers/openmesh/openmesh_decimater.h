// SPDX-License-Identifier: MIT
// simplifier.openmesh: OpenMesh 9's Decimater (incremental halfedge collapses, Garland & Heckbert
// quadric priority) as an HMR method.
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::openmesh_decimater {

//! The Decimater modules besides ModQuadric (always the priority). Lengths are in mesh units.
struct Settings
{
    //! ModNormalFlipping (always on): largest angle a face normal may turn in one collapse.
    //! 90 is OpenMesh's default and forbids flips.
    double max_normal_deviation_deg = 90;
    //! ModHausdorff: a collapse is legal only when the input vertices assigned to the changed
    //! faces stay within `hausdorff_tolerance` of them (OpenMesh's vertex-sampled Hausdorff).
    bool hausdorff = false;
    double hausdorff_tolerance = 0;
    //! ModAspectRatio: a collapse may not create a face whose aspect ratio (OpenMesh's measure,
    //! 1 = equilateral) is worse than `min_aspect_ratio` unless it was already that bad.
    bool aspect_ratio = false;
    double min_aspect_ratio = 5;
    //! ModEdgeLength: only edges not longer than `max_edge_length` are collapsed.
    bool edge_length = false;
    double max_edge_length = 0;
};

//! \brief Simplifies `input` with OpenMesh's Decimater.
//!
//! The input is copied into an OpenMesh TriMesh (double precision), scaled about its bounding box
//! centre to unit diagonal (so that OpenMesh's float priorities neither underflow nor depend on
//! the mesh's units), decimated, and read back. Collapses are halfedge collapses: a surviving
//! vertex keeps its input position, so output vertex i is exactly input vertex vertex_origin[i].
//!
//! Error (ModQuadric's unit): ModQuadric gives each vertex the sum of the plane quadrics of its
//! faces weighted by face area, and a collapse v0 -> v1 the error Q(p1) = sum_f A_f d_f(p1)^2
//! over the merged quadrics: area times squared distance, mesh units^4. The weight of a merged
//! quadric, W = sum_f A_f (the trace of its 3x3 part), is tracked beside it, and
//! sqrt(Q(p1) / W) is the area-weighted RMS distance of the kept vertex to the planes of the
//! input faces it now stands for, in mesh units. reported_error is the largest such value over
//! all collapses done, evaluated when the collapse is done. A MaxError target E makes a collapse
//! illegal when Q(p1) > E^2 W, i.e. it bounds that RMS plane distance (not the Hausdorff
//! distance, which is larger: on fandisk at 10% of the faces the reported value is 0.56 of the
//! measured symmetric Hausdorff), but as evaluated when the Decimater queued the collapse: OpenMesh
//! re-rates only the one-ring of a collapsed vertex, so a queued collapse into a vertex whose
//! quadric grew since can exceed E (measured: 12% over on fandisk, 2-3% on footbones). The result
//! then carries a warning with the reached value. Scalars: "collapses", "skipped_faces",
//! "max_quadric_error" (mesh units^4).
//!
//! Faces OpenMesh refuses (complex edges or vertices of non-manifold input, repeated corners) are
//! skipped with a warning that counts them; they are missing from the output.
//! \pre check_mesh(input) passed. \throw InvalidInputError when the input has no face OpenMesh
//! accepts, Cancelled.
//! \note OpenMesh's error stream (omerr) is muted while faces are added; it is process-wide.
SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress);

}  // namespace meshdiff::openmesh_decimater

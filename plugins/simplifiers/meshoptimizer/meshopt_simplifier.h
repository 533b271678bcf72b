// SPDX-License-Identifier: MIT
// simplifier.meshoptimizer: meshoptimizer 0.18's edge-collapse simplifier (meshopt_simplify) and
// its vertex-clustering simplifier (meshopt_simplifySloppy) as an HMR method.
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::meshopt {

enum class Mode {
    Simplify,  //!< meshopt_simplify: quadric edge collapses, keeps topology, may stop early
    Sloppy     //!< meshopt_simplifySloppy: vertex clustering on a grid, ignores topology
};

struct Settings
{
    Mode mode = Mode::Simplify;
    //! With a face target: the largest error meshoptimizer may introduce, relative to the mesh
    //! extent (meshopt_simplifyScale, the largest side of the bounding box); 1 = no limit.
    //! Ignored with a MaxError target, which sets it to E / scale.
    double target_error = 1.0;
    //! meshopt_SimplifyLockBorder: vertices on boundary edges never move (Simplify only).
    bool lock_border = false;
};

//! \brief Simplifies `input` with meshoptimizer.
//!
//! Positions go to meshoptimizer as float; the output keeps the input's double positions, because
//! both meshoptimizer methods only select vertices of the input (neither moves a vertex), so
//! output vertex i is exactly input vertex vertex_origin[i]. Unused vertices are dropped and the
//! rest numbered in order of first use.
//!
//! Reported error: meshoptimizer's `result_error` (relative to the extent) times
//! meshopt_simplifyScale, i.e. in mesh units. For Simplify this is the square root of the largest
//! collapse's quadric error (distance to the planes of the merged faces), not a Hausdorff bound;
//! for Sloppy it is the grid cell size used. Measured on fandisk at 10% of the faces (Simplify):
//! reported 0.00236, one-sided Hausdorff 0.0175 (input -> output) and 0.0191 (output -> input),
//! so the reported value is about 0.13 of the measured distance. Scalars: "relative_error" (as
//! meshoptimizer gives it), "scale" (meshopt_simplifyScale, mesh units).
//!
//! Face targets (FaceCount, Ratio) give meshoptimizer 3 × faces as target index count, capped by
//! settings.target_error; MaxError E gives target index count 0 and target_error E / scale.
//! Sloppy's error is its grid cell size, far above the surface deviation it causes, so with a
//! MaxError target it keeps many more faces than Simplify (cow at 0.5% of the diagonal: 5614 of
//! 5804 faces against 866).
//! A result more than 0.5% off the face target, or an error above E, is a warning that says
//! what was reached. meshopt_simplify stops above the target when no collapse within the error
//! limit keeps the topology; meshopt_simplifySloppy never exceeds the target but takes the finest
//! grid under it, and the next finer grid jumps above it: it lands up to a grid step below
//! (measured at 10% targets: 3-11% below on cow, fandisk, footbones, armadillo).
//! \pre check_mesh(input) passed; input has faces.
//! \throw InvalidInputError for an empty input or more than 2^32 - 1 indices, Cancelled.
SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress);

}  // namespace meshdiff::meshopt

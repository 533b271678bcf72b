// SPDX-License-Identifier: MIT
// simplifier.draco: Google Draco 1.5 lossy compression as an HMR method (the paper's §2.1
// extension to compression): the mesh is encoded at a position quantization and decoded again.
#pragma once

#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::draco_coder {

struct Settings
{
    int quantization_bits = 11;  //!< position quantization, 1..30
    int compression_level = 7;   //!< 0 (fastest) .. 10 (smallest); Draco speed = 10 - level
};

//! \brief The largest distance between an input vertex and its decoded position.
//!
//! Draco quantizes positions on one cubic grid: with r the largest side of the bounding box (of
//! the float positions; r = 1 for a single point) and b bits, the step is
//! delta = r / (2^b - 1) and each coordinate is rounded to the nearest grid value, an error of at
//! most delta / 2 per axis, hence at most sqrt(3) delta / 2 in space. Draco works in float, so
//! each axis gets 8 float ulps of max(|coordinate|) + r on top (input rounding to float, the
//! quantize and dequantize arithmetic):
//!   bound = sqrt(3) (delta / 2 + 8 * 2^-24 (max|c| + r)).
//! Every point of a decoded triangle is the same barycentric mix of its corners' displacements,
//! so the bound also holds for the whole surface (both one-sided Hausdorff distances between the
//! input and the decoded mesh are <= bound when the connectivity is kept).
//! \pre 1 <= bits <= 30.
double quantization_bound(const TriangleMesh& input, int bits);

//! \brief Encodes `input` with Draco (positions only) and decodes it again.
//!
//! The output is the decoded mesh: it keeps every face with three distinct corners (faces with a
//! repeated corner are dropped with a warning, Draco cannot encode them), so a face or ratio
//! target below the input's face count is not reached: a warning says so. compressed_bytes is
//! the size of that positions-only stream. reported_error = quantization_bound(); a MaxError
//! target below it is a warning. Scalars: "compressed_bytes", "bits_per_vertex",
//! "quantization_step" (delta, mesh units), "quantization_bits".
//!
//! vertex_origin: Draco reorders points and faces (and splits non-manifold points). The mesh is
//! encoded a second time with each point's input index as a lossless uint32 generic attribute.
//! Positions quantize on the same grid in both streams (same values), so both decode to the same
//! triangles up to point and face order; this is checked, and the output is then the id stream's
//! decoded mesh with its exact ids, i.e. the geometry of the positions-only stream that
//! compressed_bytes measures. Should the check fail, the output is the positions-only decode with
//! each point mapped to the smallest input index decoded at the same position (a warning says so).
//! \pre check_mesh(input) passed. \throw InvalidInputError when the input has no face with three
//! distinct corners, or Draco fails to encode or decode (its message); ParamError for settings
//! out of range; Cancelled.
SimplifyResult simplify(const TriangleMesh& input, const SimplifyTarget& target,
                        const Settings& settings, Progress& progress);

}  // namespace meshdiff::draco_coder

// SPDX-License-Identifier: MIT
// Checks every simplifier test shares: result invariants, face targets, closed topology kept,
// no flipped faces, and the measured Hausdorff distance (metric.hausdorff's algorithm).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "meshdiff/mesh.h"
#include "meshdiff/simplifier.h"

namespace meshdiff::test {

//! A real mesh of ../shared/data loaded through the built reader plugins.
//! \pre the file exists (guard with MESHDIFF_REQUIRE_DATA). \throw what the reader throws.
TriangleMesh load_data_mesh(const std::filesystem::path& name);

//! GoogleTest failures unless: the output passes check_mesh, has faces, references every
//! vertex, has one vertex_origin entry per output vertex, each < input vertices, and the
//! reported error is finite and >= 0.
void expect_valid_result(const TriangleMesh& input, const SimplifyResult& result);

//! GoogleTest failures unless two results are identical: positions, faces, vertex origins,
//! reported error, compressed bytes (the determinism every method promises).
void expect_same_result(const SimplifyResult& a, const SimplifyResult& b);

//! The result's scalar named `key`; a test failure (and -1) when there is none.
double scalar_of(const SimplifyResult& result, const std::string& key);

//! |faces − target| <= relative · target.
void expect_faces_near(const SimplifyResult& result, std::size_t target, double relative = 0.005);

//! Output closed, edge- and vertex-manifold, consistently oriented, with the input's genus
//! and component count (the input must be closed and manifold too).
void expect_same_closed_topology(const TriangleMesh& input, const TriangleMesh& output);

//! Largest angle in degrees between an output face's normal and the normal of the input face
//! closest to the output face's centroid (exact closest point). < 90 means no face flipped.
//! Zero-area output faces are skipped.
double max_normal_deviation_deg(const TriangleMesh& input, const TriangleMesh& output);

//! One-sided Hausdorff upper bounds both ways, from metric.hausdorff's bounded algorithm.
struct HausdorffUpper
{
    double a_to_b = 0;
    double b_to_a = 0;
    double symmetric() const { return a_to_b > b_to_a ? a_to_b : b_to_a; }
};
//! \param relative_tolerance times a's bounding-box diagonal: the bound's slack.
HausdorffUpper hausdorff_upper(const TriangleMesh& a, const TriangleMesh& b,
                               double relative_tolerance = 1e-5);

}  // namespace meshdiff::test

// SPDX-License-Identifier: MIT
// metric.distance: the paper's minimum distance metric (§3.1, eq. 1), exact or Monte Carlo.
#pragma once

#include <cstdint>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/correspondence.h"

namespace meshdiff::distance {

//! Per BASE vertex p: e(p, S') and its signed form: the sign of (p − q)·n'(q), n'(q) the
//! pseudo-normal of S' at the closest point q (pseudo_normal: the face normal inside a face, the
//! angle-weighted pseudo-normal on an edge or at a vertex), which is + exactly outside a closed,
//! consistently oriented manifold S' whichever face sharing q the query returned. On open or
//! inconsistently oriented meshes the sign is the side of the nearest piece of surface, as
//! oriented there; the Monte Carlo variant uses the sample's face normal.
struct DistanceFields
{
    std::vector<double> unsigned_distance;
    std::vector<double> signed_distance;
    std::size_t normals_opposite = 0;  //!< pairs with n(p)·n'(q) < 0, the same n'(q)
};

//! \brief Exact distance: q is the exact closest point on the triangles of S' (the comparison
//! pair). \throw Cancelled
DistanceFields exact_distance(const Comparison& cmp, NormalCheck check,
                              Progress& progress = Progress::none());

//! \brief `samples` points on S', uniform by area, drawn from `seed` (the paper's Monte Carlo
//! variant); q ranges over those points only, so e is an upper bound of the exact distance that
//! converges to it as `samples` grows. Deterministic for a given seed at any thread count.
//! \pre samples >= 1. \throw Cancelled
DistanceFields montecarlo_distance(const Comparison& cmp, std::int64_t samples, std::uint64_t seed,
                                   Progress& progress = Progress::none());

//! Uniform random points on a mesh by area, with the face each lies on (deterministic).
struct SurfaceSamples
{
    std::vector<Vec3> points;
    std::vector<std::uint32_t> faces;
};
SurfaceSamples sample_surface(const TriangleMesh& mesh, std::int64_t samples, std::uint64_t seed);

}  // namespace meshdiff::distance

// SPDX-License-Identifier: MIT
#include "distance.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "meshdiff/correspondence.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/point_kd_tree.h"
#include "meshdiff/pseudo_normal.h"

namespace meshdiff::distance {

namespace {

double sign_of(const Vec3& p, const Vec3& q, const Vec3& n)
{
    return dot(p - q, n) < 0 ? -1.0 : 1.0;
}

// A double in [0, 1) from the top 53 bits: the same on every platform, unlike
// std::uniform_real_distribution whose algorithm the standard leaves open.
double unit(std::mt19937_64& rng)
{
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

DistanceFields exact_distance(const Comparison& cmp, NormalCheck check, Progress& progress)
{
    const auto& pairs = cmp.pairs(check, progress);
    const auto& base = cmp.base();
    const auto& other = cmp.other();
    // n'(q) on an edge or at a vertex is the angle-weighted pseudo-normal (DESIGN §3), from
    // OTHER's adjacency (shared with metric.hausdorff and the curvature metrics). The face
    // normals are computed where read: with BASE as OTHER (the reverse direction of a 50M scan)
    // storing them would cost 24 bytes per BASE face.
    const PairNormals normals(pairs, *shared_adjacency(cmp, other), cmp.threads());
    DistanceFields out;
    // Count: the normal check sums into the signed field's storage before the field is
    // written, and the base's vertex normals are never made. Reject made them for the pairs.
    out.normals_opposite =
        check == NormalCheck::Count
            ? count_normals_opposite(base, normals, out.signed_distance, cmp.threads())
            : count_normals_opposite(normals, cmp.base_vertex_normals(), cmp.threads());
    out.unsigned_distance.resize(pairs.size());
    out.signed_distance.resize(pairs.size());
    parallel_for(pairs.size(), cmp.threads(), [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            const ClosestPoint& c = pairs[v];
            out.unsigned_distance[v] = c.distance;
            // A vertex on OTHER is +0, whatever the rounding of its pair's point.
            out.signed_distance[v] =
                c.distance > 0 ? c.distance * sign_of(base.positions[v], c.point(other), normals[v])
                               : c.distance;
        }
    });
    return out;
}

SurfaceSamples sample_surface(const TriangleMesh& mesh, std::int64_t samples, std::uint64_t seed)
{
    if (samples < 1) {
        throw InvalidInputError("montecarlo: samples must be >= 1");
    }
    std::vector<double> cdf(mesh.n_faces());
    double total = 0;
    for (std::size_t f = 0; f < mesh.n_faces(); ++f) {
        total += face_area(mesh, f);
        cdf[f] = total;
    }
    if (!(total > 0)) {
        throw InvalidInputError("montecarlo: OTHER has zero surface area");
    }
    std::mt19937_64 rng(seed);
    SurfaceSamples s;
    s.points.reserve(static_cast<std::size_t>(samples));
    s.faces.reserve(static_cast<std::size_t>(samples));
    for (std::int64_t i = 0; i < samples; ++i) {
        const double r = unit(rng) * total;
        auto f =
            static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), r) - cdf.begin());
        f = std::min(f, mesh.n_faces() - 1);
        // Uniform point in a triangle: reflect (u, v) into the lower half of the unit square.
        double u = unit(rng), v = unit(rng);
        if (u + v > 1) {
            u = 1 - u;
            v = 1 - v;
        }
        const Face& t = mesh.faces[f];
        const Vec3& a = mesh.positions[t[0]];
        s.points.push_back(a + u * (mesh.positions[t[1]] - a) + v * (mesh.positions[t[2]] - a));
        s.faces.push_back(static_cast<std::uint32_t>(f));
    }
    return s;
}

DistanceFields montecarlo_distance(const Comparison& cmp, std::int64_t samples, std::uint64_t seed,
                                   Progress& progress)
{
    const SurfaceSamples s = sample_surface(cmp.other(), samples, seed);
    progress.check(0.3, "monte carlo samples");
    const PointKdTree tree(s.points);
    const auto& base = cmp.base();
    const auto& fn = cmp.other_face_normals();
    const auto& bn = cmp.base_vertex_normals();
    DistanceFields out;
    out.unsigned_distance.resize(base.n_vertices());
    out.signed_distance.resize(base.n_vertices());
    std::vector<char> opposite(base.n_vertices(), 0);
    parallel_for(base.n_vertices(), cmp.threads(), [&](std::size_t b, std::size_t e) {
        for (std::size_t v = b; v < e; ++v) {
            const std::uint32_t k = tree.nearest(base.positions[v]);
            const double d = norm(base.positions[v] - s.points[k]);
            const Vec3& n = fn[s.faces[k]];
            out.unsigned_distance[v] = d;
            out.signed_distance[v] = d * sign_of(base.positions[v], s.points[k], n);
            opposite[v] = dot(bn[v], n) < 0;
        }
    });
    out.normals_opposite =
        static_cast<std::size_t>(std::count(opposite.begin(), opposite.end(), 1));
    progress.check(1.0, "monte carlo distance");
    return out;
}

}  // namespace meshdiff::distance

// SPDX-License-Identifier: MIT
#include "meshdiff/pseudo_normal.h"

#include <algorithm>
#include <cmath>

#include "meshdiff/parallel.h"

namespace meshdiff {

FeatureKind feature_of(const ClosestPoint& q)
{
    const int zeros = (q.bary[0] <= 0) + (q.bary[1] <= 0) + (q.bary[2] <= 0);
    return zeros == 0 ? FeatureKind::Face : zeros == 1 ? FeatureKind::Edge : FeatureKind::Vertex;
}

namespace {

// normal(g): the unit normal of face g, stored or computed.
template <class FaceNormal>
Vec3 pseudo_normal_with(const MeshAdjacency& adjacency, const FaceNormal& normal,
                        const ClosestPoint& q)
{
    const Vec3 own = normal(q.face);
    const FeatureKind kind = feature_of(q);
    if (kind == FeatureKind::Face) {
        return own;
    }
    const TriangleMesh& mesh = adjacency.mesh();
    const Face& t = mesh.faces[q.face];
    Vec3 sum{0, 0, 0};
    if (kind == FeatureKind::Edge) {
        // The edge is opposite the corner of weight 0.
        const int zero = q.bary[0] <= 0 ? 0 : q.bary[1] <= 0 ? 1 : 2;
        const std::uint32_t u = t[(zero + 1) % 3], w = t[(zero + 2) % 3];
        const auto faces = adjacency.faces_of(u);
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const std::uint32_t g = faces[i];
            const Face& o = mesh.faces[g];
            // A face that repeats u is listed once per corner: count it once.
            if ((i > 0 && faces[i - 1] == g) || (o[0] != w && o[1] != w && o[2] != w)) {
                continue;
            }
            sum += normal(g);
        }
    } else {
        const int corner = q.bary[0] > 0 ? 0 : q.bary[1] > 0 ? 1 : 2;
        const std::uint32_t v = t[corner];
        const auto faces = adjacency.faces_of(v);
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const std::uint32_t g = faces[i];
            const Face& o = mesh.faces[g];
            if ((i > 0 && faces[i - 1] == g) || o[0] == o[1] || o[1] == o[2] || o[2] == o[0]) {
                continue;  // a collapsed face has no angle at v
            }
            const int k = o[0] == v ? 0 : o[1] == v ? 1 : 2;
            const Vec3& a = mesh.positions[v];
            const Vec3 e1 = mesh.positions[o[(k + 1) % 3]] - a;
            const Vec3 e2 = mesh.positions[o[(k + 2) % 3]] - a;
            const double angle = std::atan2(norm(cross(e1, e2)), dot(e1, e2));
            sum += angle * normal(g);
        }
    }
    // A fold or an inconsistently oriented edge can cancel the sum: then the face's own.
    const double len2 = squared_norm(sum);
    return len2 > 1e-24 * std::max(1.0, squared_norm(own)) ? sum : own;
}

}  // namespace

Vec3 pseudo_normal(const MeshAdjacency& adjacency, std::span<const Vec3> face_normals,
                   const ClosestPoint& q)
{
    return pseudo_normal_with(
        adjacency, [&](std::size_t f) -> const Vec3& { return face_normals[f]; }, q);
}

Vec3 pseudo_normal(const MeshAdjacency& adjacency, const ClosestPoint& q)
{
    const TriangleMesh& mesh = adjacency.mesh();
    return pseudo_normal_with(
        adjacency, [&](std::size_t f) { return face_unit_normal(mesh, f); }, q);
}

PairNormals::PairNormals(std::span<const ClosestPoint> pairs, const MeshAdjacency& adjacency,
                         int threads)
    : pairs_(pairs), mesh_(&adjacency.mesh()), slot_(pairs.size())
{
    // Slots in pair order (serial: cheap, and the same at any thread count), then the normals
    // in parallel.
    std::vector<std::uint32_t> special;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (pairs[i].face != no_face && feature_of(pairs[i]) != FeatureKind::Face) {
            slot_[i] = static_cast<std::uint32_t>(special.size());
            special.push_back(static_cast<std::uint32_t>(i));
        }
    }
    normals_.resize(special.size());
    parallel_for(special.size(), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            normals_[k] = pseudo_normal(adjacency, pairs[special[k]]);
        }
    });
}

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
#include "simplifier_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hausdorff.h"
#include "topology.h"
#include "meshdiff/geometry.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/registry.h"
#include "meshdiff/closest_point.h"
#include "meshdiff/triangle_bvh.h"
#include "test_support.h"

namespace meshdiff::test {

TriangleMesh load_data_mesh(const std::filesystem::path& name)
{
    Registry registry;
    registry.load_directory(plugin_dir());
    return load_mesh(registry, (shared_data_dir() / name).string());
}

void expect_valid_result(const TriangleMesh& input, const SimplifyResult& result)
{
    const TriangleMesh& out = result.mesh;
    EXPECT_NO_THROW(check_mesh(out, "simplified"));
    EXPECT_GT(out.n_faces(), 0u);
    std::vector<char> used(out.n_vertices(), 0);
    for (const Face& f : out.faces)
        for (std::uint32_t v : f)
            if (v < used.size())
                used[v] = 1;
    std::size_t unused = 0;
    for (char u : used) unused += u ? 0 : 1;
    EXPECT_EQ(unused, 0u) << "unreferenced output vertices";
    ASSERT_EQ(result.vertex_origin.size(), out.n_vertices());
    for (std::uint32_t o : result.vertex_origin) ASSERT_LT(o, input.n_vertices());
    EXPECT_TRUE(std::isfinite(result.reported_error));
    EXPECT_GE(result.reported_error, 0.0);
}

void expect_same_result(const SimplifyResult& a, const SimplifyResult& b)
{
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
    EXPECT_EQ(a.mesh.faces, b.mesh.faces);
    EXPECT_EQ(a.vertex_origin, b.vertex_origin);
    EXPECT_EQ(a.reported_error, b.reported_error);
    EXPECT_EQ(a.compressed_bytes, b.compressed_bytes);
}

double scalar_of(const SimplifyResult& result, const std::string& key)
{
    for (const auto& [k, v] : result.scalars)
        if (k == key)
            return v;
    ADD_FAILURE() << "no scalar " << key;
    return -1;
}

void expect_faces_near(const SimplifyResult& result, std::size_t target, double relative)
{
    const double faces = static_cast<double>(result.mesh.n_faces());
    EXPECT_LE(std::abs(faces - static_cast<double>(target)), relative * static_cast<double>(target))
        << "reached " << result.mesh.n_faces() << " faces for a target of " << target;
}

void expect_same_closed_topology(const TriangleMesh& input, const TriangleMesh& output)
{
    const topology::TopologyCounts in = topology::count_topology(input);
    const topology::TopologyCounts out = topology::count_topology(output);
    ASSERT_EQ(in.boundary_edges, 0u) << "input is not closed";
    ASSERT_EQ(in.non_manifold_edges + in.non_manifold_vertices, 0u) << "input is not manifold";
    EXPECT_EQ(out.boundary_edges, 0u);
    EXPECT_EQ(out.non_manifold_edges, 0u);
    EXPECT_EQ(out.non_manifold_vertices, 0u);
    EXPECT_EQ(out.inconsistent_edges, 0u);
    EXPECT_EQ(out.components, in.components);
    EXPECT_EQ(out.genus, in.genus);
}

double max_normal_deviation_deg(const TriangleMesh& input, const TriangleMesh& output)
{
    const TriangleBvh index(input);
    const std::vector<Vec3> in_normals = face_normals(input);
    double worst = 0;
    for (const Face& f : output.faces) {
        const Vec3& a = output.positions[f[0]];
        const Vec3& b = output.positions[f[1]];
        const Vec3& c = output.positions[f[2]];
        const Vec3 n = cross(b - a, c - a);
        if (norm(n) <= 0)
            continue;
        const ClosestPoint q = index.closest((a + b + c) / 3.0);
        const double cosine = std::clamp(dot(normalized(n), in_normals[q.face]), -1.0, 1.0);
        worst = std::max(worst, std::acos(cosine) * 180.0 / std::numbers::pi);
    }
    return worst;
}

HausdorffUpper hausdorff_upper(const TriangleMesh& a, const TriangleMesh& b,
                               double relative_tolerance)
{
    hausdorff::Settings settings;
    settings.tolerance = relative_tolerance * bounding_box(a).diagonal();
    settings.face_bounds = false;
    HausdorffUpper h;
    h.a_to_b = hausdorff::one_sided(a, b, settings).upper;
    h.b_to_a = hausdorff::one_sided(b, a, settings).upper;
    return h;
}

}  // namespace meshdiff::test

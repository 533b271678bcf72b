// SPDX-License-Identifier: MIT
// The camera-move proxies (apps/gui/view_proxy.cpp): coarse, a subset of the mesh's vertices,
// and colours carried over through the vertex map.
#include "view_proxy.h"

#include <gtest/gtest.h>

#include "meshdiff/geometry.h"
#include "meshdiff/shapes.h"

using namespace meshdiff;

TEST(ViewProxy, ACoarseSubsetOfTheMeshAndNoneForSmallMeshes)
{
    const TriangleMesh sphere = shapes::uv_sphere(1.0, 400, 200);  // ~160k triangles
    const gui::ProxyMesh p = gui::make_proxy(sphere, 20000);
    ASSERT_GT(p.mesh.n_faces(), 1000u);
    EXPECT_LE(p.mesh.n_faces(), 22000u);  // about the target
    ASSERT_EQ(p.to_full.size(), p.mesh.n_vertices());
    for (std::size_t i = 0; i < p.to_full.size(); ++i) {
        ASSERT_LT(p.to_full[i], sphere.n_vertices());
        EXPECT_EQ(p.mesh.positions[i], sphere.positions[p.to_full[i]]);  // a subset, unmoved
    }
    for (const Face& f : p.mesh.faces) {
        for (const auto v : f) {
            ASSERT_LT(v, p.mesh.n_vertices());
        }
    }
    // It still looks like the sphere: its area within a few per cent.
    EXPECT_NEAR(surface_area(p.mesh), surface_area(sphere), 0.05 * surface_area(sphere));
    // Colours follow the vertex map.
    std::vector<int> ids(sphere.n_vertices());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = int(i);
    const std::vector<int> carried = gui::gather(ids, p);
    for (std::size_t i = 0; i < carried.size(); ++i) {
        EXPECT_EQ(carried[i], int(p.to_full[i]));
    }
    // A mesh already small enough gets no proxy: it is drawn itself.
    EXPECT_TRUE(gui::make_proxy(shapes::icosphere(1.0, 3), 20000).mesh.faces.empty());
}

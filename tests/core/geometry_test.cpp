// SPDX-License-Identifier: MIT
#include "meshdiff/geometry.h"

#include <cmath>

#include <gtest/gtest.h>

#include "meshdiff/shapes.h"

using namespace meshdiff;

namespace {

// A torus of 600 × 200 vertices (past the size where the sums split by vertex range) with
// one vertex per ring moved, so that no two neighbourhoods are alike.
TriangleMesh bumpy_torus()
{
    TriangleMesh m = shapes::torus(1.0, 0.3, 600, 200);
    for (std::size_t v = 0; v < m.n_vertices(); v += 7) {
        m.positions[v] = 1.01 * m.positions[v];
    }
    return m;
}

}  // namespace

TEST(Geometry, VertexSumsAreTheSerialFaceOrderSumsAtAnyThreadCount)
{
    const TriangleMesh m = bumpy_torus();
    ASSERT_GT(m.n_vertices(), 65536u);
    // The independent sums: one serial pass over the faces, in face order.
    std::vector<Vec3> n(m.n_vertices());
    std::vector<double> a(m.n_vertices(), 0.0);
    for (std::size_t f = 0; f < m.n_faces(); ++f) {
        const Face& t = m.faces[f];
        const Vec3 c =
            cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
        for (std::uint32_t v : t) {
            n[v] += c;
            a[v] += face_area(m, f) / 3;
        }
    }
    for (Vec3& x : n) {
        x = normalized(x);
    }
    for (int threads : {1, 2, 3, 0}) {
        EXPECT_EQ(vertex_normals(m, threads), n) << threads << " threads";
        EXPECT_EQ(vertex_areas(m, threads), a) << threads << " threads";
    }
    // And the vertex areas add up to the surface area.
    double total = 0;
    for (double x : a) {
        total += x;
    }
    EXPECT_NEAR(total, surface_area(m), 1e-9 * total);
}

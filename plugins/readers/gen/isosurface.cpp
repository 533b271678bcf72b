// SPDX-License-Identifier: MIT
#include "isosurface.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "meshdiff/errors.h"

namespace meshdiff::gen {

double demo_field(const Vec3& p)
{
    struct Blob
    {
        Vec3 c;
        double r;
    };
    // Two overlapping blobs (a neck with a saddle between them) and two separate ones.
    static const Blob blobs[] = {{{-0.55, 0.1, 0.05}, 0.42},
                                 {{0.05, 0.2, -0.05}, 0.36},
                                 {{0.6, -0.55, 0.3}, 0.3},
                                 {{-0.3, -0.7, -0.45}, 0.26}};
    double f = 0;
    for (const Blob& b : blobs) {
        f += std::exp(-squared_norm(p - b.c) / (b.r * b.r));
    }
    // A ring around z, tilted, far enough from the blobs to stay its own handle.
    const Vec3 q{p.x - 0.35, p.y - 0.1, p.z - 0.65};
    const double rho = std::hypot(q.x, q.y + 0.3 * q.z);
    const double ring = (rho - 0.45) * (rho - 0.45) + q.z * q.z;
    f += 0.9 * std::exp(-ring / (0.16 * 0.16));
    return f;
}

TriangleMesh marching_tetrahedra(const ScalarFunction& f, double iso, double lo, double hi,
                                 int resolution)
{
    if (resolution < 2 || resolution > 4096 || !(lo < hi)) {
        throw InvalidInputError("isosurface: resolution must be in [2, 4096] and lo < hi");
    }
    const int n = resolution;
    const int m = n + 1;  // samples per axis
    const double h = (hi - lo) / n;
    auto grid_index = [m](int i, int j, int k) {
        return (static_cast<std::int64_t>(k) * m + j) * m + i;
    };
    auto grid_point = [&](std::int64_t g) {
        const auto i = static_cast<int>(g % m), j = static_cast<int>((g / m) % m),
                   k = static_cast<int>(g / (static_cast<std::int64_t>(m) * m));
        return Vec3{lo + i * h, lo + j * h, lo + k * h};
    };
    // Sampled slab by slab: the cubes of layer k read only the samples of planes k and k+1, so
    // two planes are kept (16·m² bytes) instead of the whole grid (8·m³: 8.6 GB at 1024). Values
    // exactly at the iso level are nudged outside so that no surface vertex sits on a grid point
    // (which would create zero-length edges and pinched vertices).
    const std::size_t plane = static_cast<std::size_t>(m) * m;
    std::vector<double> planes(2 * plane);
    auto sample_plane = [&](int k) {
        double* out = planes.data() + static_cast<std::size_t>(k & 1) * plane;
        for (int j = 0; j < m; ++j) {
            for (int i = 0; i < m; ++i) {
                double v = f(Vec3{lo + i * h, lo + j * h, lo + k * h}) - iso;
                if (v == 0 || !std::isfinite(v)) {
                    v = -1e-12;
                }
                out[static_cast<std::size_t>(j) * m + i] = v;
            }
        }
    };
    // The value at grid index g, which lies on plane k or k+1 of the layer being cut.
    auto value_at = [&](std::int64_t g) {
        const auto u = static_cast<std::size_t>(g);
        return planes[((u / plane) & 1) * plane + u % plane];
    };
    sample_plane(0);

    TriangleMesh mesh;
    // The vertex made on each cut edge, for the cubes that share the edge. An edge's upper end
    // b lies on plane k or k+1 of layer k, and layer k+1 reads planes k+1 and k+2 only: so the
    // edges are kept in two maps by the parity of b's plane, and the map of plane k-1 is cleared
    // as layer k starts. Memory stays O(resolution²), like the samples, not O(output).
    std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex[2];
    // The key: a and which of the 7 Freudenthal steps leads to b (b - a is one of them), so it
    // fits 64 bits at any resolution (a·m³ + b overflowed past m = 2642).
    const std::int64_t mm = static_cast<std::int64_t>(m) * m;
    const std::int64_t steps[7] = {1, m, m + 1, mm, mm + 1, mm + m, mm + m + 1};
    auto vertex_on = [&](std::int64_t a, std::int64_t b) {
        if (a > b) {
            std::swap(a, b);
        }
        const std::int64_t d = b - a;
        const auto code = static_cast<std::uint64_t>(std::find(steps, steps + 7, d) - steps);
        const std::uint64_t key = static_cast<std::uint64_t>(a) * 8 + code;
        auto& edges = edge_vertex[static_cast<std::size_t>(b / mm) & 1];
        auto [it, fresh] =
            edges.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        if (fresh) {
            const double va = value_at(a), vb = value_at(b);
            const double t = va / (va - vb);
            mesh.positions.push_back(grid_point(a) + t * (grid_point(b) - grid_point(a)));
        }
        return it->second;
    };
    // Emits a triangle oriented so that its normal points from `inside` to `outside`.
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3& towards_out) {
        const Vec3 nrm =
            cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        if (dot(nrm, towards_out) < 0) {
            std::swap(b, c);
        }
        mesh.faces.push_back({a, b, c});
    };

    // Freudenthal split: the six tetrahedra (0, e_p0, e_p0+e_p1, 1) for the permutations of
    // the axes; every cube is split the same way, so faces match between neighbours.
    static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                    {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < n; ++k) {
        sample_plane(k + 1);               // overwrites plane k-1, which layer k no longer reads
        edge_vertex[(k + 1) & 1].clear();  // edges ending on plane k-1
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                // A cube whose eight corners lie on one side holds no surface: skipped before
                // its six tetrahedra (most cubes of a fine grid).
                {
                    const std::int64_t g0 = grid_index(i, j, k);
                    const bool s0 = value_at(g0) > 0;
                    bool mixed = false;
                    for (const std::int64_t d : steps) {  // the other seven corners
                        mixed = mixed || (value_at(g0 + d) > 0) != s0;
                    }
                    if (!mixed) {
                        continue;
                    }
                }
                for (const auto& p : perms) {
                    int c[3] = {i, j, k};
                    std::int64_t t[4];
                    t[0] = grid_index(c[0], c[1], c[2]);
                    for (int s = 0; s < 3; ++s) {
                        ++c[p[s]];
                        t[s + 1] = grid_index(c[0], c[1], c[2]);
                    }
                    std::int64_t in[4], out[4];
                    int ni = 0, no = 0;
                    for (auto g : t) {
                        (value_at(g) > 0 ? in[ni++] : out[no++]) = g;
                    }
                    if (ni == 0 || no == 0) {
                        continue;
                    }
                    Vec3 ci{}, co{};
                    for (int s = 0; s < ni; ++s) {
                        ci += grid_point(in[s]) / ni;
                    }
                    for (int s = 0; s < no; ++s) {
                        co += grid_point(out[s]) / no;
                    }
                    const Vec3 dir = co - ci;
                    if (ni == 1 || no == 1) {
                        const std::int64_t apex = ni == 1 ? in[0] : out[0];
                        const std::int64_t* rest = ni == 1 ? out : in;
                        emit(vertex_on(apex, rest[0]), vertex_on(apex, rest[1]),
                             vertex_on(apex, rest[2]), dir);
                    } else {
                        // Two inside, two outside: the cut is a quad a-b-c-d around the tet.
                        const auto a = vertex_on(in[0], out[0]), b = vertex_on(in[0], out[1]),
                                   c2 = vertex_on(in[1], out[1]), d = vertex_on(in[1], out[0]);
                        emit(a, b, c2, dir);
                        emit(a, c2, d, dir);
                    }
                }
            }
        }
    }
    return mesh;
}

}  // namespace meshdiff::gen

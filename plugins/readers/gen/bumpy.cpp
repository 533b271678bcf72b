// SPDX-License-Identifier: MIT
#include "bumpy.h"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "meshdiff/errors.h"

namespace meshdiff::gen {

namespace {

struct Wave
{
    Vec3 direction;
    double phase;
};

//! splitmix64: the directions and phases of the waves, the same on every platform.
std::uint64_t next(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double uniform(std::uint64_t& state)
{
    return static_cast<double>(next(state) >> 11) * 0x1.0p-53;
}

}  // namespace

TriangleMesh bumpy_sphere(double radius, int frequency, double amplitude, int octaves,
                          std::uint64_t seed)
{
    if (!(frequency >= 1 && radius > 0 && amplitude >= 0 && amplitude < 0.5 && octaves >= 0)) {
        throw InvalidInputError("bumpy: frequency >= 1, radius > 0, amplitude in [0, 0.5)");
    }
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    const std::array<Vec3, 12> ico = {Vec3{-1, t, 0}, {1, t, 0},   {-1, -t, 0}, {1, -t, 0},
                                      {0, -1, t},     {0, 1, t},   {0, -1, -t}, {0, 1, -t},
                                      {t, 0, -1},     {t, 0, 1},   {-t, 0, -1}, {-t, 0, 1}};
    static const std::uint32_t faces[20][3] = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    const auto n = static_cast<std::uint64_t>(frequency);
    // Vertex ids: the 12 corners, then n-1 per icosahedron edge (30, numbered as they are first
    // met, each from its lower corner), then (n-1)(n-2)/2 inside each face.
    std::vector<std::array<std::uint32_t, 12>> edge_of(12);
    for (auto& row : edge_of) row.fill(~0u);
    std::uint32_t edges = 0;
    for (const auto& f : faces) {
        for (int s = 0; s < 3; ++s) {
            const std::uint32_t a = f[s], b = f[(s + 1) % 3];
            if (edge_of[a][b] == ~0u) {
                edge_of[a][b] = edge_of[b][a] = edges++;
            }
        }
    }
    const std::uint64_t edge_base = 12, face_base = edge_base + 30 * (n - 1);
    const std::uint64_t inner = n >= 2 ? (n - 1) * (n - 2) / 2 : 0;
    const std::uint64_t vertices = face_base + 20 * inner;
    if (vertices > std::uint64_t{0xFFFFFFFF}) {
        throw InvalidInputError("bumpy: frequency " + std::to_string(frequency) +
                                " gives more vertices than 32-bit indices hold");
    }
    TriangleMesh m;
    m.positions.resize(vertices);
    m.faces.reserve(20 * n * n);
    // The point of an edge from its lower corner: computed from that corner on both faces.
    auto on_edge = [&](std::uint32_t a, std::uint32_t b, std::uint64_t step) {
        if (a > b) {
            std::swap(a, b);
            step = n - step;
        }
        return static_cast<std::uint32_t>(edge_base + edge_of[a][b] * (n - 1) + step - 1);
    };
    for (std::uint32_t c = 0; c < 12; ++c) m.positions[c] = normalized(ico[c]);
    for (std::uint32_t a = 0; a < 12; ++a) {
        for (std::uint32_t b = a + 1; b < 12; ++b) {
            if (edge_of[a][b] == ~0u) continue;
            for (std::uint64_t s = 1; s < n; ++s) {
                const double u = double(s) / double(n);
                m.positions[on_edge(a, b, s)] = normalized((1 - u) * ico[a] + u * ico[b]);
            }
        }
    }
    for (std::uint64_t fi = 0; fi < 20; ++fi) {
        const std::uint32_t v0 = faces[fi][0], v1 = faces[fi][1], v2 = faces[fi][2];
        // (i, j): i steps towards v1, j towards v2; interior points numbered row by row.
        auto id = [&](std::uint64_t i, std::uint64_t j) -> std::uint32_t {
            if (i == 0 && j == 0) return v0;
            if (i == n && j == 0) return v1;
            if (i == 0 && j == n) return v2;
            if (j == 0) return on_edge(v0, v1, i);
            if (i == 0) return on_edge(v0, v2, j);
            if (i + j == n) return on_edge(v1, v2, j);
            // Rows j = 1..n-2 hold i = 1..n-1-j: (j-1) rows before this one.
            const std::uint64_t before = (j - 1) * (n - 1) - (j - 1) * j / 2;
            return static_cast<std::uint32_t>(face_base + fi * inner + before + i - 1);
        };
        for (std::uint64_t j = 1; j + 1 < n; ++j) {
            for (std::uint64_t i = 1; i + j < n; ++i) {
                const double u = double(i) / double(n), w = double(j) / double(n);
                m.positions[id(i, j)] =
                    normalized(ico[v0] + u * (ico[v1] - ico[v0]) + w * (ico[v2] - ico[v0]));
            }
        }
        for (std::uint64_t j = 0; j < n; ++j) {
            for (std::uint64_t i = 0; i + j < n; ++i) {
                m.faces.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
                if (i + j + 1 < n) {
                    m.faces.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
                }
            }
        }
    }
    // Displacement along the radius: octave o has amplitude 2^-o and frequency 3·2^o.
    std::uint64_t state = seed;
    std::vector<Wave> waves;
    for (int o = 0; o < octaves; ++o) {
        for (int k = 0; k < 8; ++k) {
            const double z = 2 * uniform(state) - 1, phi = 2 * std::numbers::pi * uniform(state);
            const double r = std::sqrt(1 - z * z);
            waves.push_back({Vec3{r * std::cos(phi), r * std::sin(phi), z},
                             2 * std::numbers::pi * uniform(state)});
        }
    }
    for (Vec3& p : m.positions) {
        double d = 0;
        for (int o = 0; o < octaves; ++o) {
            const double f = 3.0 * std::ldexp(1.0, o), a = std::ldexp(1.0, -o) / 8;
            for (int k = 0; k < 8; ++k) {
                const Wave& w = waves[static_cast<std::size_t>(o * 8 + k)];
                d += a * std::sin(f * dot(w.direction, p) + w.phase);
            }
        }
        p *= radius * (1 + amplitude * d);
    }
    return m;
}

}  // namespace meshdiff::gen

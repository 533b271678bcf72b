// SPDX-License-Identifier: MIT
#include "meshdiff/shapes.h"

#include <cmath>
#include <algorithm>
#include <map>
#include <tuple>

#include "meshdiff/errors.h"

namespace meshdiff::shapes {
namespace {

void require(bool ok, const char* what)
{
    if (!ok) {
        throw InvalidInputError(std::string("shape: ") + what);
    }
}

// Merges bit-identical positions (the cube's shared edges) and remaps the faces.
TriangleMesh weld(const TriangleMesh& in)
{
    TriangleMesh out;
    std::map<std::tuple<double, double, double>, std::uint32_t> index;
    std::vector<std::uint32_t> remap(in.positions.size());
    for (std::size_t i = 0; i < in.positions.size(); ++i) {
        const Vec3& p = in.positions[i];
        auto [it, fresh] =
            index.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(out.positions.size()));
        if (fresh) {
            out.positions.push_back(p);
        }
        remap[i] = it->second;
    }
    for (const Face& f : in.faces) {
        out.faces.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
    }
    return out;
}

}  // namespace

TriangleMesh icosphere(double radius, int subdivisions)
{
    require(radius > 0 && std::isfinite(radius), "icosphere radius must be > 0");
    require(subdivisions >= 0 && subdivisions <= 10, "icosphere subdivisions must be in [0, 10]");
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMesh m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (auto& p : m.positions) {
        p = normalized(p);
    }
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            auto [it, fresh] = mid.try_emplace({key.first, key.second},
                                               static_cast<std::uint32_t>(m.positions.size()));
            if (fresh) {
                m.positions.push_back(normalized(m.positions[a] + m.positions[b]));
            }
            return it->second;
        };
        std::vector<Face> faces;
        faces.reserve(m.faces.size() * 4);
        for (const Face& f : m.faces) {
            const auto a = midpoint(f[0], f[1]);
            const auto b = midpoint(f[1], f[2]);
            const auto c = midpoint(f[2], f[0]);
            faces.push_back({f[0], a, c});
            faces.push_back({f[1], b, a});
            faces.push_back({f[2], c, b});
            faces.push_back({a, b, c});
        }
        m.faces = std::move(faces);
    }
    for (auto& p : m.positions) {
        p *= radius;
    }
    return m;
}

TriangleMesh uv_sphere(double radius, int slices, int stacks)
{
    require(radius > 0 && std::isfinite(radius), "uv_sphere radius must be > 0");
    require(slices >= 3 && stacks >= 2, "uv_sphere needs slices >= 3 and stacks >= 2");
    require(static_cast<double>(slices) * stacks <= 1e8, "uv_sphere resolution too large");
    TriangleMesh m;
    m.positions.push_back({0, 0, radius});
    for (int i = 1; i < stacks; ++i) {
        const double theta = pi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * pi * j / slices;
            m.positions.push_back({radius * std::sin(theta) * std::cos(phi),
                                   radius * std::sin(theta) * std::sin(phi),
                                   radius * std::cos(theta)});
        }
    }
    m.positions.push_back({0, 0, -radius});
    const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
    auto ring = [&](int i, int j) {
        return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
    };
    for (int j = 0; j < slices; ++j) {
        m.faces.push_back({0, ring(1, j), ring(1, j + 1)});
    }
    for (int i = 1; i < stacks - 1; ++i) {
        for (int j = 0; j < slices; ++j) {
            m.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    }
    for (int j = 0; j < slices; ++j) {
        m.faces.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    }
    return m;
}

TriangleMesh torus(double major, double minor, int n_major, int n_minor)
{
    require(minor > 0 && major > minor && std::isfinite(major), "torus needs major > minor > 0");
    require(n_major >= 3 && n_minor >= 3, "torus needs n_major >= 3 and n_minor >= 3");
    require(static_cast<double>(n_major) * n_minor <= 1e8, "torus resolution too large");
    TriangleMesh m;
    for (int i = 0; i < n_major; ++i) {
        const double u = 2 * pi * i / n_major;
        for (int j = 0; j < n_minor; ++j) {
            const double v = 2 * pi * j / n_minor;
            const double w = major + minor * std::cos(v);
            m.positions.push_back({w * std::cos(u), w * std::sin(u), minor * std::sin(v)});
        }
    }
    auto id = [&](int i, int j) {
        return static_cast<std::uint32_t>((i % n_major) * n_minor + (j % n_minor));
    };
    for (int i = 0; i < n_major; ++i) {
        for (int j = 0; j < n_minor; ++j) {
            // d/du x d/dv points outward for this (u, v) order.
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return m;
}

TriangleMesh cube(double size, int n)
{
    require(size > 0 && std::isfinite(size), "cube size must be > 0");
    require(n >= 1 && n <= 4096, "cube grid must be in [1, 4096]");
    TriangleMesh raw;
    const double h = size / 2;
    // For each axis and side, a grid on the face; corners computed from integers so shared
    // edges are bit-identical and weld exactly.
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = -1; side <= 1; side += 2) {
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(raw.positions.size());
            for (int i = 0; i <= n; ++i) {
                for (int j = 0; j <= n; ++j) {
                    Vec3 p;
                    p[axis] = side * h;
                    p[a] = -h + size * i / n;
                    p[b] = -h + size * j / n;
                    raw.positions.push_back(p);
                }
            }
            auto id = [&](int i, int j) {
                return base + static_cast<std::uint32_t>(i * (n + 1) + j);
            };
            for (int i = 0; i < n; ++i) {
                for (int j = 0; j < n; ++j) {
                    // (a, b, axis) is right-handed, so a x b = +axis: flip for the - side.
                    if (side > 0) {
                        raw.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                        raw.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
                    } else {
                        raw.faces.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
                        raw.faces.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
                    }
                }
            }
        }
    }
    return weld(raw);
}

TriangleMesh plane_grid(int nx, int ny, double size)
{
    require(nx >= 1 && ny >= 1, "plane grid needs nx, ny >= 1");
    require(size > 0 && std::isfinite(size), "plane size must be > 0");
    require(static_cast<double>(nx) * ny <= 1e8, "plane resolution too large");
    TriangleMesh m;
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            m.positions.push_back({size * i / nx, size * j / ny, 0});
        }
    }
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return m;
}

double torus_gaussian_curvature(double major, double minor, double v)
{
    return std::cos(v) / (minor * (major + minor * std::cos(v)));
}

double torus_mean_curvature(double major, double minor, double v)
{
    return (major + 2 * minor * std::cos(v)) / (2 * minor * (major + minor * std::cos(v)));
}

double torus_tube_angle(double major, const Vec3& p)
{
    const double rho = std::hypot(p.x, p.y);
    return std::atan2(p.z, rho - major);
}

}  // namespace meshdiff::shapes

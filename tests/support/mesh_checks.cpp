// SPDX-License-Identifier: MIT
#include "mesh_checks.h"

#include <cmath>
#include <map>
#include <random>

#include "meshdiff/shapes.h"

namespace meshdiff::test {

TriangleMesh pinched_spheres(int small_subdivisions)
{
    TriangleMesh m = shapes::icosphere(1, 4);
    const TriangleMesh b = shapes::icosphere(0.5, small_subdivisions);
    const auto offset = static_cast<std::uint32_t>(m.positions.size());
    for (const Vec3& p : b.positions) {
        m.positions.push_back(p + Vec3{1.5, 0, 0});
    }
    for (Face f : b.faces) {
        for (auto& v : f) {
            v = v == 0 ? 0 : v + offset;
        }
        m.faces.push_back(f);
    }
    return m;
}

bool closed_and_oriented(const TriangleMesh& m)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> half;
    for (const Face& f : m.faces) {
        for (int i = 0; i < 3; ++i) {
            if (++half[{f[i], f[(i + 1) % 3]}] > 1) {
                return false;
            }
        }
    }
    for (const auto& [e, n] : half) {
        if (!half.count({e.second, e.first})) {
            return false;
        }
    }
    return true;
}

long closed_euler_characteristic(const TriangleMesh& m)
{
    return static_cast<long>(m.n_vertices()) - static_cast<long>(m.n_faces() * 3 / 2) +
           static_cast<long>(m.n_faces());
}

double enclosed_volume(const TriangleMesh& m)
{
    double v = 0;
    for (const Face& f : m.faces) {
        v += dot(m.positions[f[0]], cross(m.positions[f[1]], m.positions[f[2]])) / 6;
    }
    return v;
}

double total_area(const TriangleMesh& m)
{
    double a = 0;
    for (std::size_t f = 0; f < m.n_faces(); ++f) {
        a += face_area(m, f);
    }
    return a;
}

TriangleMesh rigidly_moved(TriangleMesh m)
{
    const Vec3 axis = normalized(Vec3{1, 2, 3});
    const double c = std::cos(0.7), s = std::sin(0.7);
    for (Vec3& p : m.positions) {
        // Rodrigues' formula.
        p = p * c + cross(axis, p) * s + axis * (dot(axis, p) * (1 - c)) + Vec3{3, -2, 5};
    }
    return m;
}

TriangleMesh radial_noise(TriangleMesh m, double a, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-a, a);
    for (Vec3& p : m.positions) {
        p += normalized(p) * u(rng);
    }
    return m;
}

double winding_number(const TriangleMesh& m, const Vec3& p)
{
    double total = 0;
    for (const Face& f : m.faces) {
        const Vec3 a = m.positions[f[0]] - p, b = m.positions[f[1]] - p, c = m.positions[f[2]] - p;
        const double la = norm(a), lb = norm(b), lc = norm(c);
        const double num = dot(a, cross(b, c));
        const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
        total += 2 * std::atan2(num, den);
    }
    return total / (4 * std::acos(-1.0));
}

}  // namespace meshdiff::test

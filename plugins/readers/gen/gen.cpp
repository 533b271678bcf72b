// SPDX-License-Identifier: MIT
#include "gen.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "bumpy.h"
#include "isosurface.h"
#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/shapes.h"

namespace meshdiff::gen {

std::vector<ParamSpec> generator_params()
{
    auto real = [](std::string key, std::string label, std::string help, double def, double lo,
                   double hi) {
        return ParamSpec{.key = std::move(key),
                         .label = std::move(label),
                         .help = std::move(help),
                         .type = ParamType::Double,
                         .default_value = def,
                         .min = lo,
                         .max = hi,
                         .unit = Unit::Length};
    };
    auto count = [](std::string key, std::string label, std::string help, std::int64_t def,
                    double lo, double hi) {
        return ParamSpec{.key = std::move(key),
                         .label = std::move(label),
                         .help = std::move(help),
                         .type = ParamType::Int,
                         .default_value = def,
                         .min = lo,
                         .max = hi,
                         .unit = Unit::Count};
    };
    return {
        real("radius", "Radius", "Sphere and icosphere radius.", 1.0, 1e-9, 1e9),
        count("subdivisions", "Subdivisions",
              "Icosphere: times the icosahedron is split (20*4^k faces).", 3, 0, 9),
        count("slices", "Slices", "UV sphere: segments around the axis.", 32, 3, 100000),
        count("stacks", "Stacks", "UV sphere: segments from pole to pole.", 16, 2, 100000),
        real("major", "Major radius", "Torus: distance from the axis to the tube centre.", 1.0,
             1e-9, 1e9),
        real("minor", "Minor radius", "Torus: tube radius (less than the major radius).", 0.3, 1e-9,
             1e9),
        count("n_major", "Segments around the axis", "Torus: segments around the z axis.", 48, 3,
              100000),
        count("n_minor", "Segments around the tube", "Torus: segments around the tube.", 24, 3,
              100000),
        real("size", "Edge length", "Cube edge length and plane side length.", 1.0, 1e-9, 1e9),
        count("n", "Grid cells", "Cube and plane: grid cells along each edge.", 10, 1, 4096),
        count("resolution", "Grid resolution",
              "Isosurface: cells along each axis of the sampling grid over [-1.5, 1.5]^3; "
              "the default 80 gives 40,760 triangles in 3 closed components, one of genus 1.",
              80, 2, 4096),
        count("frequency", "Frequency",
              "Bumpy sphere: each icosahedron face cut into frequency² triangles "
              "(20·f² in all: 64 gives 81,920, 2237 about 100M).",
              64, 1, 3000),
        ParamSpec{.key = "amplitude",
                  .label = "Bump amplitude",
                  .help = "Bumpy sphere: the largest bump as a fraction of the radius, over "
                          "the octaves (0: the plain geodesic sphere).",
                  .type = ParamType::Double,
                  .default_value = 0.05,
                  .min = 0.0,
                  .max = 0.49},
        count("octaves", "Octaves",
              "Bumpy sphere: octaves of noise, each half the amplitude "
              "and twice the frequency of the one before.",
              3, 0, 12),
        count("seed", "Seed", "Bumpy sphere: the seed of the noise's directions and phases.", 1, 0,
              2147483647),
    };
}

namespace {

//! \brief Refuses a shape whose mesh would not fit in memory, before building it: 24 bytes per
//! vertex and 12 per triangle, times the builder's peak over its result, measured (getrusage,
//! with 10% to spare): the cube's welding 3.85 (n = 1024: 302 MB of mesh, 1.16 GB peak; so
//! gen:cube?n=4096 needs about 20 GB), the plane 1.42, the UV sphere and torus 1.04. The counts
//! are doubles: 1e5 x 1e5 torus segments overflow an int.
void check_size(double vertices, double faces, double builder_factor)
{
    char count[32];
    std::snprintf(count, sizeof count, "%.3g triangles", faces);
    // generate() adds the URI to the message.
    check_memory_estimate(builder_factor * (24 * vertices + 12 * faces), count);
}

}  // namespace

std::optional<MeshCounts> counts(std::string_view uri, const ParamSet& p)
{
    std::string_view name = uri.substr(uri.find(':') + 1);
    name = name.substr(0, name.find('?'));
    auto n = [&](const char* k) { return static_cast<double>(p.get<std::int64_t>(k)); };
    auto exact = [](double v, double f) {
        return MeshCounts{.vertices = v, .faces = f, .exact = true};
    };
    try {
        if (name == "sphere") {
            const double slices = n("slices"), stacks = n("stacks");
            return exact(slices * (stacks - 1) + 2, 2 * slices * (stacks - 1));
        }
        if (name == "icosphere") {
            const double f = 20 * std::pow(4.0, n("subdivisions"));
            return exact(f / 2 + 2, f);
        }
        if (name == "torus") {
            const double segments = n("n_major") * n("n_minor");
            return exact(segments, 2 * segments);
        }
        if (name == "cube") {
            const double cells = n("n");
            return exact(6 * cells * cells + 2, 12 * cells * cells);
        }
        if (name == "plane") {
            const double cells = n("n");
            return exact((cells + 1) * (cells + 1), 2 * cells * cells);
        }
        if (name == "isosurface") {
            const double r = n("resolution");
            return MeshCounts{.vertices = 3.2 * r * r, .faces = 6.4 * r * r, .exact = false};
        }
        if (name == "bumpy") {
            const double f = n("frequency");
            return exact(10 * f * f + 2, 20 * f * f);
        }
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

TriangleMesh generate(std::string_view uri, const ParamSet& p)
{
    std::string_view name = uri.substr(uri.find(':') + 1);
    name = name.substr(0, name.find('?'));
    auto i = [&](const char* k) { return static_cast<int>(p.get<std::int64_t>(k)); };
    auto d = [&](const char* k) { return p.get<double>(k); };
    auto n = [&](const char* k) { return static_cast<double>(p.get<std::int64_t>(k)); };
    // The shape's counts (the ones the memory estimate reads) times its builder's peak.
    auto check_counts = [&](double builder_factor) {
        const MeshCounts c = *counts(uri, p);
        check_size(c.vertices, c.faces, builder_factor);
    };
    try {
        if (name == "sphere") {
            check_counts(1.15);
            return shapes::uv_sphere(d("radius"), i("slices"), i("stacks"));
        }
        if (name == "icosphere") {
            return shapes::icosphere(d("radius"), i("subdivisions"));
        }
        if (name == "torus") {
            check_counts(1.15);
            return shapes::torus(d("major"), d("minor"), i("n_major"), i("n_minor"));
        }
        if (name == "cube") {
            // The builder's peak is before welding: six grids of (n+1)² vertices each.
            const double cells = n("n");
            check_size(6 * (cells + 1) * (cells + 1), 12 * cells * cells, 4.25);
            return shapes::cube(d("size"), i("n"));
        }
        if (name == "plane") {
            check_counts(1.6);
            return shapes::plane_grid(i("n"), i("n"), d("size"));
        }
        if (name == "bumpy") {
            check_counts(1.1);
            return bumpy_sphere(d("radius"), i("frequency"), d("amplitude"), i("octaves"),
                                static_cast<std::uint64_t>(p.get<std::int64_t>("seed")));
        }
        if (name == "isosurface") {
            // Two sample planes, and a surface of about 6.4·r² triangles (40,760 at r = 80),
            // with a factor 4 for shapes of more area.
            const double r = n("resolution");
            check_size(4 * 3.2 * r * r + 2 * (r + 1) * (r + 1) / 3, 4 * 6.4 * r * r, 2);
            return marching_tetrahedra(demo_field, 0.5, -1.5, 1.5, i("resolution"));
        }
    } catch (const InvalidInputError& e) {
        throw InvalidInputError(std::string(uri) + ": " + e.what());
    }
    throw InvalidInputError(std::string(uri) + ": unknown shape '" + std::string(name) +
                            "' (known: sphere, icosphere, torus, cube, plane, isosurface, bumpy)");
}

}  // namespace meshdiff::gen

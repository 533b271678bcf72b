// SPDX-License-Identifier: MIT
// gen:bumpy: a geodesic icosphere of any size, displaced by a few octaves of smooth noise, so
// that large inputs of 1-100M triangles are not trivially smooth.
#pragma once

#include <cstdint>

#include "meshdiff/mesh.h"

namespace meshdiff::gen {

//! \brief The icosahedron's 20 faces each cut into `frequency`² triangles (class I geodesic
//! subdivision: 20·f² faces and 10·f² + 2 vertices, any f, not only powers of 2), projected to
//! the sphere of `radius`, then moved along the radius by `amplitude`·radius times a sum of
//! `octaves` octaves of noise (each half the amplitude and twice the frequency of the one
//! before; each octave the mean of 8 plane waves of seeded directions and phases). Closed,
//! genus 0, outward oriented, every vertex made once: memory is the output's own.
//! \pre frequency >= 1, radius > 0, 0 <= amplitude < 0.5 (|noise| <= 2). The same arguments give the same mesh.
TriangleMesh bumpy_sphere(double radius, int frequency, double amplitude, int octaves,
                          std::uint64_t seed);

}  // namespace meshdiff::gen

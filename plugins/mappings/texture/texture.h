// SPDX-License-Identifier: MIT
// mapping.texture: a procedural surface texture (paper §4, "surface texture and perturbation")
// that reads in grey print: iso-contour lines of the field drawn as thin ribbons on the faces,
// over light and dark alternating bands.
#pragma once

#include <cstddef>
#include <vector>

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::texture {

constexpr Rgba line_color{0.08f, 0.08f, 0.08f, 1.0f};   //!< the contour ribbons
constexpr Rgba light_band{0.93f, 0.93f, 0.93f, 1.0f};   //!< bands 0, 2, 4, ...
constexpr Rgba dark_band{0.62f, 0.62f, 0.62f, 1.0f};    //!< bands 1, 3, 5, ...
constexpr Rgba plain_color{0.85f, 0.85f, 0.85f, 1.0f};  //!< the surface with `bands` off

struct TextureSettings
{
    //! The range the levels span (`range`, `centre`, `overflow_threshold`); the colormap and
    //! `reverse` are not used.
    mapping::ColormapSettings colors;
    int levels = 10;            //!< contour lines over the range, >= 1
    double line_width = 0.003;  //!< ribbon width, fraction of the bounding-box diagonal
    double lift = 0.0005;       //!< ribbon offset along the face normal, fraction of the diagonal
    bool bands = true;          //!< light/dark alternating bands between the lines
};

//! Spacing of the contour levels: (hi − lo) / (levels + 1), 0 for a degenerate range.
double contour_spacing(const MapRange& range, int levels);

//! \brief The contour values: lo + k·D for k = 1..levels, D = contour_spacing (evenly spaced
//! inside the range, which they cut into levels + 1 bands); empty when D == 0.
std::vector<double> contour_levels(const MapRange& range, int levels);

//! \brief Band of a valid value v: floor((v − lo) / D) clamped to [0, levels] (band k lies
//! between levels k and k + 1; values outside the range clamp); 0 when D == 0.
int band_of(double v, const MapRange& range, int levels);

//! One piece of an iso-contour: the line of level `levels[level]` across face `face`.
struct Segment
{
    Vec3 a, b;
    std::size_t face = 0;
    int level = 0;
};

//! \brief Marching triangles on per-vertex values, linear along each edge: for every face whose
//! three values are valid and every level L, a vertex is "above" when v > L; a face with
//! vertices on both sides gets the segment between the two points where L crosses its edges (each
//! computed from the edge's lower vertex index, so that neighbouring faces share their endpoints
//! bit for bit). Zero-length segments (L touching one corner) are dropped.
std::vector<Segment> contour_segments(const TriangleMesh& mesh, const std::vector<double>& values,
                                      const std::vector<double>& levels, double overflow_threshold);

//! \brief Appends the ribbon of one segment: a quad of 4 vertices and 2 triangles in the plane
//! of its face (unit normal `n`), `width` wide (the segment is its centre line), lifted by
//! `lift` along n; every vertex gets `color`. A degenerate segment or normal appends nothing.
void append_ribbon(TriangleMesh& out, const Segment& s, const Vec3& n, double width, double lift,
                   const Rgba& color);

//! \brief The texture mapping: `geometry` holds the ribbons of contour_segments (line_color),
//! the mesh colours are the bands (or plain_color), NaN, infinite and overflowed values take
//! their special colours and get no contour. The colour bar shows the bands with the contour
//! values dark; the legend says "contours every D (units of FIELD)".
//! \throw InvalidInputError when the field is not one value per vertex;
//!        ParamError when levels < 1.
MappingOutput contour_texture(const MappingInput& input, const TextureSettings& settings);

}  // namespace meshdiff::texture

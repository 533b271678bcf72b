// SPDX-License-Identifier: MIT
// mapping.glyph: the paper's box glyphs (§4, "Box-Glyph and Animation"), with its high-pass and
// low-pass filters.
#pragma once

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::glyph {

//! Colour of the base mesh under the glyphs (vertices without a special value).
constexpr Rgba base_mesh_color{0.7f, 0.7f, 0.7f, 1.0f};

struct GlyphSettings
{
    mapping::ColormapSettings colors;  //!< glyph colours and the range that scales the lengths
    double scale = 0.05;               //!< length of the longest glyph, fraction of the diagonal
    double width = 0.005;              //!< box width, fraction of the diagonal
    double high_pass = 0;              //!< glyphs with |v| < high_pass are hidden (field units)
    double low_pass = default_overflow_threshold;  //!< glyphs with |v| > low_pass are hidden
};

//! \brief Whether vertex value v gets a glyph: valid (finite, |v| <= overflow threshold),
//! non-zero, and high_pass <= |v| <= low_pass. (A vertex whose normal is zero, such as an
//! unreferenced one, gets none either: it has no direction.)
bool passes_filters(double v, const GlyphSettings& settings);

//! \brief Appends one closed box of 8 vertices and 12 outward triangles: a square of side
//! `width` centred on `base`, extruded by `length` along the unit vector `dir`; every vertex gets
//! `color`. \pre dir is a unit vector, width > 0, length > 0.
void append_box(TriangleMesh& out, const Vec3& base, const Vec3& dir, double length, double width,
                const Rgba& color);

//! \brief The glyph mapping. For each vertex p with passes_filters(v): a box from p along
//! sign(v)·n(p), of length scale·diag·min(|v|, m)/m with m = max(|lo|, |hi|) of the colour range
//! (so the longest glyph of `range=data` is scale·diag long and lengths are proportional to the
//! values), width width·diag, in the colour of v. diag is the mesh's bounding-box diagonal and
//! n the unit vertex normal (input.vertex_normals, else area-weighted face normals).
//! Output: `geometry` (the boxes, colours in geometry.colors), `glyph_count`, the colour bar,
//! and mesh colours base_mesh_color except at overflowed and undefined values, which take
//! their special colours (they get no glyph).
//! \throw InvalidInputError when the field or vertex_normals do not have one entry per vertex.
MappingOutput box_glyphs(const MappingInput& input, const GlyphSettings& settings);

}  // namespace meshdiff::glyph

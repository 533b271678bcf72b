// SPDX-License-Identifier: MIT
// The Mapping interface: a scalar field becomes what the renderer draws (paper §4).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/field.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"
#include "meshdiff/closest_point.h"

namespace meshdiff {

//! The value range a field is mapped over (lo <= hi), after `range=data|fixed|percentile`
//! and the centring of signed fields on zero.
struct MapRange
{
    double lo = 0, hi = 1;
};

//! \brief What a mapping reads. Only `mesh` and `field` are always set; a mapping that needs
//! one of the optional inputs and does not get it throws InvalidInputError naming it.
struct MappingInput
{
    const TriangleMesh& mesh;  //!< the mesh the field lives on
    const ScalarField& field;  //!< one value per vertex of `mesh` (Location::Vertex)
    //! Vertex normals of `mesh` (glyphs); the mapping computes them when null.
    const std::vector<Vec3>* vertex_normals = nullptr;
    //! The other mesh of the comparison (overlay, animation blend).
    const TriangleMesh* other = nullptr;
    //! Comparison pair on `other` of every vertex of `mesh` (animation blend); empty if none.
    std::span<const ClosestPoint> pairs{};
};

//! One line of the legend next to the colour bar: a colour and what it means.
struct LegendEntry
{
    Rgba color;
    std::string label;  //!< "overflow (|v| > 3.4e10): 12 vertices"
};

//! \brief What the renderer draws for one mapping. Every vector is empty or one per vertex of
//! the input mesh, unless said otherwise.
struct MappingOutput
{
    std::vector<Rgba> colors;  //!< per-vertex colour, alpha in `a` (transparency)
    MapRange range;            //!< the range the colours span (for the colour bar)
    //! Colour bar: colours at evenly spaced values from range.lo to range.hi (first = lo).
    std::vector<Rgba> ramp;
    std::vector<LegendEntry> legend;  //!< special colours: overflow, non-finite, meshes
    //! Extra triangles to draw (glyph boxes, the other mesh of an overlay), with their own
    //! per-vertex colours in geometry.colors.
    TriangleMesh geometry;
    std::size_t glyph_count = 0;  //!< glyph boxes in `geometry` (mapping.glyph)
    //! Translation the renderer applies to the input mesh (overlay registration); `geometry`
    //! is already in the registered frame.
    Vec3 mesh_offset{0, 0, 0};
    //! Ranked animation: vertex i appears in the frames with t >= reveal[i], t in [0, 1].
    std::vector<float> reveal;
    //! Ranked animation (blend): at time t vertex i is drawn at lerp(position, target, t).
    std::vector<Vec3> blend_target;
};

//! \brief A visual mapping. Stateless and const.
class MESHDIFF_CORE_API Mapping
{
public:
    virtual ~Mapping();
    //! \throw InvalidInputError, ParamError
    virtual MappingOutput map(const MappingInput& input, const ParamSet& params) const = 0;
};

}  // namespace meshdiff

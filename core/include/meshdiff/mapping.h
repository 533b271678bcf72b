// SPDX-License-Identifier: MIT
// The Mapping interface: a scalar field becomes what the renderer draws (paper §4).
#pragma once

#include <vector>

#include "meshdiff/export.h"
#include "meshdiff/field.h"
#include "meshdiff/mesh.h"
#include "meshdiff/params.h"

namespace meshdiff {

//! The value range a field is mapped over; a signed field is centred on zero by the host.
struct MapRange
{
    double lo = 0, hi = 1;
};

struct MappingInput
{
    const TriangleMesh& mesh;  //!< the mesh the field lives on (glyphs need normals)
    const ScalarField& field;
    MapRange range;
};

//! Per-vertex colours and alpha, and optional extra geometry (glyph boxes) with its colours.
struct MappingOutput
{
    std::vector<Rgba> colors;  //!< empty or one per vertex
    TriangleMesh geometry;     //!< extra triangles to draw (glyphs); colours in geometry.colors
    std::vector<std::string> legend;  //!< "grey: overflow (> 3.4e10)" lines for the colour bar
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

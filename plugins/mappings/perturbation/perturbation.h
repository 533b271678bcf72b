// SPDX-License-Identifier: MIT
// mapping.perturbation: the paper's surface perturbation (§4, "surface texture and
// perturbation"): BASE displaced along its vertex normals by the value, so that differences show
// as bumps.
#pragma once

#include <optional>

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::perturbation {

//! Colour of the displaced surface with `color=none`: plain light grey, shaded by the renderer.
constexpr Rgba plain_color{0.8f, 0.8f, 0.8f, 1.0f};

struct PerturbationSettings
{
    //! The range that scales the bumps (and, with `colormap`, colours them); `colors.colormap`
    //! is used only when `colormap` is set.
    mapping::ColormapSettings colors;
    //! Colour the bumps with this map; none: plain_color.
    std::optional<mapping::ColormapId> colormap;
    //! Height of a bump at |v| = m (m = max(|lo|, |hi|) of the range), as a fraction of the
    //! bounding-box diagonal: the largest bump of `range=data` is scale·diag high.
    double scale = 0.05;
    //! Signed: positive values bump outward and negative ones inward; unsigned: |v| outward.
    bool signed_values = true;
};

//! \brief Height of the bump of a valid value v, in mesh units: scale·diag·min(|v|, m)/m, with
//! the sign of v when `signed_values` (so heights are proportional to the values and clamp at
//! the range's largest magnitude m, like colours); m == 0 means every value of the range is
//! zero, so a non-zero v lies beyond it and gets the full scale·diag.
double bump_height(double v, double m, double diag, const PerturbationSettings& settings);

//! \brief The perturbation mapping. `geometry` is a copy of the mesh (same vertices, same faces)
//! with vertex i moved to p_i + bump_height(v_i)·n_i, n_i the unit vertex normal
//! (input.vertex_normals, else area-weighted face normals); NaN, infinite and overflowed values
//! are not moved and take their special colours. geometry.colors: plain_color, or the colormap
//! colour of v. The input mesh's own `colors` are those colours with alpha 0, so that the
//! renderer draws only the displaced copy (a fully transparent fragment neither shows nor writes
//! depth). The legend says how tall a bump is per unit of the field ("bump height: 1 unit of
//! distance = 0.0123 mesh units") and counts the values left undisplaced.
//! \throw InvalidInputError when the field or vertex_normals do not have one entry per vertex.
MappingOutput displace(const MappingInput& input, const PerturbationSettings& settings);

}  // namespace meshdiff::perturbation

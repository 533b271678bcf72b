// SPDX-License-Identifier: MIT
// mapping.transparency: the paper's transparency mapping (§4): low differences fade out.
#pragma once

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::transparency {

struct TransparencySettings
{
    mapping::ColormapSettings colors;
    double min_alpha = 0.1;  //!< alpha of the lowest difference, in [0, 1]
    double max_alpha = 1.0;  //!< alpha of the highest difference, in [0, 1], >= min_alpha
    double gamma = 1.0;      //!< > 0; above 1 fades more of the low values
};

//! \brief Alpha of a difference at strength s in [0, 1]: min + (max − min)·s^gamma.
double alpha_at(double s, const TransparencySettings& settings);

//! \brief Colours from the colormap, alpha from the difference's strength s: for an unsigned
//! field its position in the range (0 at lo, 1 at hi), for a signed one |v| / m with
//! m = max(|lo|, |hi|) clamped to 1, so that zero is the faintest either way; `reverse` changes
//! the colours, not the alphas. Overflowed and undefined values keep their special colours at
//! max_alpha.
//! \throw InvalidInputError when the field is not one value per vertex;
//!        ParamError when min_alpha > max_alpha.
MappingOutput fade_by_value(const MappingInput& input, const TransparencySettings& settings);

}  // namespace meshdiff::transparency

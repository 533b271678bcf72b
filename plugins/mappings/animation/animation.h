// SPDX-License-Identifier: MIT
// mapping.animation: the paper's ranked animation (§4, "Box-Glyph and Animation"). The mapping
// gives every vertex its time or its target; the renderer writes the frames.
#pragma once

#include <vector>

#include "colorize.h"
#include "meshdiff/mapping.h"

namespace meshdiff::animation {

enum class Mode {
    Reveal,  //!< vertices appear one rank after the other
    Blend    //!< every vertex moves towards its comparison pair on OTHER
};

struct AnimationSettings
{
    mapping::ColormapSettings colors;
    Mode mode = Mode::Reveal;
    bool descending = true;  //!< reveal: the largest difference first
};

//! \brief Reveal times in rank order: vertex of rank r (0-based) gets r / (n − 1), 0 when n = 1.
//! Valid values (finite, |v| <= overflow_threshold) are ranked by their key — the value, or |v|
//! when `by_magnitude` (signed fields: the paper ranks "according to the magnitude of the
//! difference") — ascending or descending, ties broken by the lower vertex index; overflowed and
//! undefined values come after every valid one, by vertex index. The order is total, so the
//! times are deterministic.
std::vector<float> reveal_times(const std::vector<double>& values, bool by_magnitude,
                                bool descending, double overflow_threshold);

//! \brief The animation mapping: colours and colour bar from the colormap, then
//! reveal: `reveal` = reveal_times(field, by magnitude for a signed field, ...);
//! blend: `blend_target[i]` = the point of pair i on OTHER (a vertex without a pair, face ==
//! no_face, stays where it is).
//! \throw InvalidInputError when the field is not one value per vertex, or for blend when
//!        input.pairs is missing or not one pair per vertex.
MappingOutput animate(const MappingInput& input, const AnimationSettings& settings);

}  // namespace meshdiff::animation

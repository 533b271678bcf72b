// SPDX-License-Identifier: MIT
// The colour range of a figure group: one field drawn over one or more meshes (a triptych, a
// study's strip of methods) on one range, chosen by a rule that one outlier cannot set.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/component.h"
#include "meshdiff/mapping.h"
#include "meshdiff/registry.h"
#include "meshdiff/render/figures.h"

namespace meshdiff::engine {

//! \brief A range rule, parsed:
//! - `clip:P` (the default, `clip:99`): from the pooled minimum up to the pooled P-th percentile
//!   (50 < P <= 100); a signed field, symmetric about 0 up to the P-th percentile of |v|. The
//!   values beyond are drawn in the end colour, marked on the bar and counted;
//! - `data`: the pooled minimum and maximum, the paper's dynamic scaling (§4);
//! - `percentile:P`: the pooled P-th and (100 − P)-th percentiles (0 <= P < 50);
//! - `fixed:LO,HI`: given by hand (LO < HI).
struct RangeRule
{
    enum class Kind { Clip, Data, Percentile, Fixed };
    Kind kind = Kind::Clip;
    double p = 99;          //!< Clip and Percentile
    double lo = 0, hi = 1;  //!< Fixed
};

//! \throw ParamError naming the text and the forms above.
RangeRule parse_range_rule(std::string_view text);
std::string format_range_rule(const RangeRule& rule);

struct FigureRange
{
    MapRange range;
    bool is_signed = false;            //!< some value is negative: centred on 0 (Clip, Data)
    std::size_t below = 0, above = 0;  //!< valid values outside the range, drawn at its ends
    std::size_t left_out = 0;          //!< overflowed or undefined: not in any range
    bool empty = true;                 //!< no valid value at all: nothing to colour
    RangeRule rule;
};

//! \brief The range of `rule` over every valid value (finite, |v| <= `overflow_threshold`) of
//! every field in `fields`, pooled.
FigureRange pooled_range(const std::vector<const std::vector<double>*>& fields,
                         const RangeRule& rule, double overflow_threshold);

//! The `fixed:LO,HI` text that makes a mapping use exactly this range (17 digits).
std::string fixed_range_text(const MapRange& range);

//! What the caption says about the range: "up to the 99th percentile of the values (37 above
//! it, drawn in the top colour; range rule `data` for the full range)".
std::string describe_range(const FigureRange& r);

//! Whether a mapping takes a `range` parameter (the colormaps do; overlay, animation do not).
bool takes_range(const ComponentInfo& mapping);

//! \brief Makes a figure's mapping use `range` (compare --images, the GUI: clip:99 of the
//! field): sets `MAPPING.range=fixed:LO,HI` in `overrides`, unless they already give the mapping
//! a range of its own (by id or short name; `data` is the paper's dynamic scaling), the mapping
//! takes none, or the range is empty. \return whether it did.
bool use_figure_range(const ComponentInfo& mapping, const FigureRange& range,
                      ParamOverrides& overrides);

//! Marks the values a range clipped on its colour bar: the caps and a note per clipped end
//! ("349 above 2.496e+05 (top cap)").
void mark_clipped(render::ColorBar& bar, const FigureRange& range);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// The `range` parameter of every colour mapping: which values span the colormap (paper §4,
// "dynamically scaled to the range of the data"), and how values are placed in it.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/mapping.h"

namespace meshdiff::mapping {

//! \brief A parsed `range` parameter.
//! - `data`: min..max of the valid values (finite, |v| <= overflow threshold): the paper's
//!   dynamic scaling;
//! - `fixed:LO,HI`: a range given by hand, e.g. one range shared across several meshes;
//! - `percentile:P`: the P-th and (100 − P)-th percentiles of the valid values (numpy's default
//!   linear rule, as in Stats), which clips outliers; 0 <= P < 50, P = 0 is `data`.
struct RangeSpec
{
    enum class Mode { Data, Fixed, Percentile };
    Mode mode = Mode::Data;
    double lo = 0, hi = 1;  //!< Fixed only
    double percent = 0;     //!< Percentile only
    friend bool operator==(const RangeSpec&, const RangeSpec&) = default;
};

//! \brief Parses "data", "fixed:LO,HI" (finite numbers, LO < HI) or "percentile:P" (0 <= P < 50);
//! spaces around the numbers are allowed.
//! \throw ParamError "range: 'fixed:1' ...: expected ..." naming the text and the rule it breaks.
RangeSpec parse_range(std::string_view text);
//! The text form, the inverse of parse_range ("data", "fixed:0,1", "percentile:5").
std::string format_range(const RangeSpec& spec);

//! True when v takes a colour of the map: finite and |v| <= overflow_threshold.
inline bool is_valid_value(double v, double overflow_threshold)
{
    return std::isfinite(v) && std::abs(v) <= overflow_threshold;
}

//! \brief The range a field is mapped over.
//! \param centre when true (a signed field with `centre` set), [lo, hi] becomes [−m, m] with
//!        m = max(|lo|, |hi|), so that zero sits in the middle of the map.
//! \return lo <= hi; lo == hi when every valid value is equal. With no valid value at all,
//!         [0, 1], or [−1, 1] when centred.
MapRange resolve_range(const std::vector<double>& values, const RangeSpec& spec, bool centre,
                       double overflow_threshold);

//! \brief Position of v in the range: (v − lo) / (hi − lo) clamped to [0, 1]. A degenerate range
//! (lo == hi) gives 0.5 for v == lo when `centred` (zero is the middle colour) and 0 otherwise
//! (every value is the low end, as the paper's blue for "no difference"); below lo 0, above 1.
//! \pre v is finite.
double normalize(double v, const MapRange& range, bool centred);

}  // namespace meshdiff::mapping

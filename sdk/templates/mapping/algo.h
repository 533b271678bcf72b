// template_kind.template_name: the algorithm, as plain functions the test calls directly: values up
// to `threshold` blue, above it red, NaN and infinities grey, beyond the overflow threshold magenta
// (DESIGN §3). Replace with your mapping.
#pragma once

#include <vector>

#include <meshdiff/mapping.h>

namespace template_name {

inline constexpr meshdiff::Rgba below{0.2f, 0.3f, 0.9f, 1}, above{0.9f, 0.2f, 0.1f, 1},
    undefined{0.5f, 0.5f, 0.5f, 1}, overflow{1, 0, 1, 1};

//! One colour per value, with a legend entry for each special colour that is used.
meshdiff::MappingOutput map(const std::vector<double>& values, double threshold,
                            double overflow_threshold);

}  // namespace template_name

// SPDX-License-Identifier: MIT
// The seven colormaps of the mapping plugins (paper §4) and linear lookup in their tables.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/mesh.h"

namespace meshdiff::mapping {

//! The colormaps; each is also registered as its own mapping, `mapping.<name>`.
enum class ColormapId { Rainbow, Gray, WhiteBlackWhite, RedBlackGreen, Viridis, Cividis, Coolwarm };

//! The short names in declaration order: "rainbow", "gray", "white_black_white",
//! "red_black_green", "viridis", "cividis", "coolwarm" (the `colormap` choice values).
const std::vector<std::string>& colormap_names();
std::string_view colormap_name(ColormapId id);
//! \throw ParamError "colormap: 'jet' is not one of: rainbow, gray, ..."
ColormapId parse_colormap(std::string_view name);
//! True for the paper's maps of signed differences (white_black_white, red_black_green) and the
//! diverging coolwarm: their middle colour stands for zero.
bool is_diverging(ColormapId id);

//! \brief The colour at position t of the map (0 = low end, 1 = high end), linear between the
//! table's control points; t outside [0, 1] clamps and NaN gives the low end. Alpha is 1.
//! `reverse` reads the map from the other end: sample(id, t, true) == sample(id, 1 − t).
Rgba sample(ColormapId id, double t, bool reverse = false);

//! \brief The colour bar: `n` colours at t = i / (n − 1), i = 0..n−1. \pre n >= 2.
std::vector<Rgba> ramp(ColormapId id, bool reverse, int n = 256);

}  // namespace meshdiff::mapping

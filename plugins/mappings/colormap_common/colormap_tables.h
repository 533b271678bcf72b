// SPDX-License-Identifier: MIT
// The colormap tables: published data, written once, interpolated linearly by colormap.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <span>

namespace meshdiff::mapping {

//! One control point: linear RGB, each channel in [0, 1].
using Rgb = std::array<float, 3>;

//! \brief Evenly spaced control points of one map: point i sits at t = i / (size − 1).
//! Viridis and cividis: the 256 entries of matplotlib's `_viridis_data` and `_cividis_data`
//! (van der Walt & Smith 2015; Nuñez, Anderton & Renslow 2018). Coolwarm: the 33 points of
//! Moreland's CoolWarmFloat33 table ("Diverging Color Maps for Scientific Visualization", 2009),
//! as matplotlib ships them. The paper's maps (§4): rainbow = blue, cyan, green, yellow, red (the
//! fully saturated hue ramp 240° → 0°, which is exactly linear between these five points), gray =
//! black → white, white_black_white = white → black → white, red_black_green = red → black →
//! green.
std::span<const Rgb> viridis_table();
std::span<const Rgb> cividis_table();
std::span<const Rgb> coolwarm_table();
std::span<const Rgb> rainbow_table();
std::span<const Rgb> gray_table();
std::span<const Rgb> white_black_white_table();
std::span<const Rgb> red_black_green_table();

}  // namespace meshdiff::mapping

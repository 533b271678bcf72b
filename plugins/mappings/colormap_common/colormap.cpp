// SPDX-License-Identifier: MIT
#include "colormap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "colormap_tables.h"
#include "meshdiff/errors.h"

namespace meshdiff::mapping {
namespace {

std::span<const Rgb> table(ColormapId id)
{
    switch (id) {
        case ColormapId::Rainbow:
            return rainbow_table();
        case ColormapId::Gray:
            return gray_table();
        case ColormapId::WhiteBlackWhite:
            return white_black_white_table();
        case ColormapId::RedBlackGreen:
            return red_black_green_table();
        case ColormapId::Viridis:
            return viridis_table();
        case ColormapId::Cividis:
            return cividis_table();
        case ColormapId::Coolwarm:
            return coolwarm_table();
    }
    return gray_table();
}

}  // namespace

const std::vector<std::string>& colormap_names()
{
    static const std::vector<std::string> names = {
        "rainbow", "gray",    "white_black_white", "red_black_green",
        "viridis", "cividis", "coolwarm"};
    return names;
}

std::string_view colormap_name(ColormapId id)
{
    return colormap_names()[static_cast<std::size_t>(id)];
}

ColormapId parse_colormap(std::string_view name)
{
    const auto& names = colormap_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) {
            return static_cast<ColormapId>(i);
        }
    }
    std::string known;
    for (const auto& n : names) {
        known += (known.empty() ? "" : ", ") + n;
    }
    throw ParamError("colormap: '" + std::string(name) + "' is not one of: " + known);
}

bool is_diverging(ColormapId id)
{
    return id == ColormapId::WhiteBlackWhite || id == ColormapId::RedBlackGreen ||
           id == ColormapId::Coolwarm;
}

Rgba sample(ColormapId id, double t, bool reverse)
{
    const std::span<const Rgb> points = table(id);
    if (!(t >= 0)) {  // NaN and negatives
        t = 0;
    }
    t = std::min(t, 1.0);
    if (reverse) {
        t = 1 - t;
    }
    const double x = t * static_cast<double>(points.size() - 1);
    // note: the upper index is clamped so that t = 1 reads the last point exactly.
    const std::size_t i = std::min(static_cast<std::size_t>(x), points.size() - 2);
    const double f = x - static_cast<double>(i);
    const Rgb& a = points[i];
    const Rgb& b = points[i + 1];
    const auto mix = [f](float u, float v) {
        return static_cast<float>(static_cast<double>(u) + (static_cast<double>(v) - u) * f);
    };
    return {mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2]), 1.0f};
}

std::vector<Rgba> ramp(ColormapId id, bool reverse, int n)
{
    std::vector<Rgba> out;
    out.reserve(static_cast<std::size_t>(std::max(n, 2)));
    const int count = std::max(n, 2);
    for (int i = 0; i < count; ++i) {
        out.push_back(sample(id, static_cast<double>(i) / (count - 1), reverse));
    }
    return out;
}

}  // namespace meshdiff::mapping

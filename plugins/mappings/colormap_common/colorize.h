// SPDX-License-Identifier: MIT
// Pseudo-colouring (paper §4) shared by every mapping plugin: the colormap parameters, the
// colours of overflowed and undefined values, the colour bar and its legend.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "colormap.h"
#include "meshdiff/mapping.h"
#include "meshdiff/stats.h"
#include "value_range.h"

namespace meshdiff::mapping {

//! Colour of a value whose magnitude exceeds the overflow threshold (DESIGN §3): magenta, a hue
//! none of the seven maps reaches.
constexpr Rgba overflow_color{1.0f, 0.0f, 1.0f, 1.0f};
//! Colour of a value that is NaN or infinite (an undefined curvature, ...): brown, far from
//! every map as well.
constexpr Rgba nonfinite_color{0.55f, 0.27f, 0.07f, 1.0f};
//! Entries of the colour bar `ramp`.
constexpr int ramp_size = 256;

//! \brief How a field becomes colours.
struct ColormapSettings
{
    ColormapId colormap = ColormapId::Rainbow;
    bool reverse = false;
    RangeSpec range;
    //! Signed fields (FieldKind::Signed) only: centre the range on zero.
    bool centre = true;
    double overflow_threshold = default_overflow_threshold;
};

//! \brief The parameters every colour mapping declares: `reverse`, `range`, `centre`,
//! `overflow_threshold`; with `with_colormap`, first a `colormap` choice (default
//! `default_map`) for the mappings that colour with a chosen map (glyph, transparency,
//! animation).
std::vector<ParamSpec> colormap_param_specs(bool with_colormap,
                                            ColormapId default_map = ColormapId::Rainbow);

//! \brief Reads the parameters of colormap_param_specs. `fixed_map` is the map of a colormap
//! mapping (mapping.viridis, ...); without it the `colormap` parameter chooses.
//! \throw ParamError for a bad `range` or `colormap`.
ColormapSettings colormap_settings(const ParamSet& params, const ColormapId* fixed_map = nullptr);

//! \brief Per-vertex colours of a field and everything the colour bar needs.
struct Colorized
{
    std::vector<Rgba> colors;         //!< one per value
    MapRange range;                   //!< the range used
    bool centred = false;             //!< the range was centred on zero (signed field, `centre`)
    std::vector<Rgba> ramp;           //!< ramp_size colours from range.lo to range.hi
    std::vector<LegendEntry> legend;  //!< overflow and non-finite lines, only when counted
    std::size_t overflow = 0, nonfinite = 0;
};

//! \brief Maps every value: position in the range (clamped), then the colormap; an overflowed
//! value gets overflow_color and a NaN or infinite one nonfinite_color, and the legend names
//! each with its count ("overflow (|v| > 3.4e+10): 12 vertices").
Colorized colorize(const ScalarField& field, const ColormapSettings& settings);

//! \brief Position in [0, 1] of a valid value in a Colorized's range (see normalize).
inline double position(const Colorized& c, double v)
{
    return normalize(v, c.range, c.centred);
}

//! \brief Copies range, ramp and legend of `c` into `out`.
void set_colour_bar(MappingOutput& out, const Colorized& c);

//! \brief Checks that the field fits the mesh: Location::Vertex and one value per vertex.
//! \throw InvalidInputError "mapping.glyph: field 'distance' has 10 values, but the mesh has 12
//!        vertices"
void check_field(const MappingInput& input, std::string_view mapping_id);

//! A number as legend lines show it: three significant digits ("0.00451", "3.49").
std::string legend_number(double v);

//! The field's name for a legend line, "the field" when it has none.
std::string legend_field_name(const ScalarField& field);

//! \brief Parses "#rrggbb" or "#rrggbbaa" (the '#' optional, hex digits in any case) into a
//! colour with channels in [0, 1].
//! \throw ParamError "KEY: 'xyz' is not a colour #rrggbb or #rrggbbaa".
Rgba parse_hex_color(std::string_view key, std::string_view text);

}  // namespace meshdiff::mapping

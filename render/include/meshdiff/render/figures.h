// SPDX-License-Identifier: MIT
// The 2-D parts of a figure, drawn on the CPU: colour bars (PNG and hand-written SVG) and
// histograms drawn in the colormap (paper §4: the metrics become pictures).
#pragma once

#include <string>
#include <vector>

#include "meshdiff/mapping.h"
#include "meshdiff/stats.h"
#include "meshdiff/render/font.h"
#include "meshdiff/render/image.h"

namespace meshdiff::render {

struct Tick
{
    double value;
    std::string label;
};

//! \brief Round tick values (1, 2 or 5 × 10^k apart) inside [lo, hi], about `target` of them.
//! A degenerate range (lo == hi) gives the one tick lo; non-finite bounds give none.
std::vector<Tick> nice_ticks(double lo, double hi, int target = 5);

//! A number for a label: 4 significant digits, "0" for a signed zero.
std::string format_number(double v);

//! \brief The ramp colour at `v`: linear between the entries, which sit evenly from range.lo to
//! range.hi; v outside the range clamps. An empty ramp gives mid grey.
Rgba ramp_color(const std::vector<Rgba>& ramp, const MapRange& range, double v);

//! \brief What a colour bar shows: a titled ramp with ticks, then the legend's special colours
//! (overflow, undefined, the meshes of an overlay) and plain note lines.
struct ColorBar
{
    std::string title;  //!< "distance [length]"
    MapRange range;
    std::vector<Rgba> ramp;
    std::vector<LegendEntry> legend;
    std::vector<std::string> notes;
    //! Values beyond the range, drawn in its end colours: a triangular cap marks each clipped
    //! end (matplotlib's `extend`), and a note line counts them.
    std::size_t clipped_low = 0, clipped_high = 0;
};

//! \brief A vertical colour bar `height` pixels tall (lo at the bottom), as wide as its labels.
//! `scale` multiplies every size (1: 14 px text). An empty ramp draws only title and legend.
Image draw_color_bar(const Font& font, const ColorBar& bar, int height, double scale = 1.0);

//! The same bar as a standalone SVG (rects and text, DejaVu Sans), `height` px tall.
std::string color_bar_svg(const Font& font, const ColorBar& bar, int height);

//! \brief A histogram of `h`, each bar filled with the ramp colour of its bin centre, with value
//! and count axes. \param title drawn above the plot.
Image draw_histogram(const Font& font, const Histogram& h, const ColorBar& colors,
                     const std::string& title, int width, int height, double scale = 1.0);

//! `bin,lower,upper,count` rows of the histogram, edges with 17 significant digits.
std::string histogram_csv(const Histogram& h);

//! Escapes & < > " ' for XML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace meshdiff::render

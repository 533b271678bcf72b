// SPDX-License-Identifier: MIT
// A small line-plot helper for the study figures: error against face count or time, one line
// per method. SVG is written as text; PNG is drawn on the renderer's CPU image.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace meshdiff::engine {

struct PlotSeries
{
    std::string name;
    std::vector<std::pair<double, double>> points;  //!< (x, y), drawn in this order
};

struct Plot
{
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;  //!< log10 axes; non-positive values are left out
    std::vector<PlotSeries> series;
    int width = 720, height = 480;
};

//! The plot's frame in data coordinates, with "nice" ticks (1-2-5 steps, or decades on log
//! axes). Exposed for tests.
struct PlotAxis
{
    double lo = 0, hi = 1;      //!< data range shown (log10 units on a log axis)
    std::vector<double> ticks;  //!< tick positions in the same units
    bool log = false;
};
PlotAxis plot_axis(std::vector<double> values, bool log);

//! \brief Where a plot's data go on its canvas, the same for the SVG and the PNG: the axes of all
//! series' points, the margins (room for tick labels and the legend) and the plot area.
struct PlotFrame
{
    PlotAxis x, y;
    double left = 80, top = 40;  //!< margins before the plot area, pixels
    double w = 0, h = 0;         //!< the plot area, pixels
    //! The canvas position of axis units (log10 units on a log axis).
    double map_x(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * w; }
    double map_y(double v) const { return top + h - (v - y.lo) / (y.hi - y.lo) * h; }
};
PlotFrame plot_frame(const Plot& plot);

//! Distinct colours for up to 10 series (Tableau 10), cycling beyond.
std::array<unsigned char, 3> series_color(std::size_t i);

//! A self-contained SVG document of the plot.
std::string plot_svg(const Plot& plot);

//! The plot as a PNG, written atomically. \throw IOError.
void write_plot_png(const Plot& plot, const std::filesystem::path& path);

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// The PNG form of a Plot, drawn on the renderer's CPU image with its figure font.
#include <cmath>

#include "meshdiff/render/font.h"
#include "meshdiff/render/image.h"
#include "meshdiff/engine/plot.h"

namespace meshdiff::engine {

void write_plot_png(const Plot& p, const std::filesystem::path& path)
{
    using render::Align;
    using render::Rgba8;
    const render::Font& font = render::Font::default_font();
    render::Image img(p.width, p.height);
    const PlotFrame frame = plot_frame(p);
    const PlotAxis &ax = frame.x, &ay = frame.y;
    const double left = frame.left, top = frame.top, w = frame.w, h = frame.h;
    auto map_x = [&](double v) { return frame.map_x(v); };
    auto map_y = [&](double v) { return frame.map_y(v); };
    const Rgba8 black{0, 0, 0, 255}, grid{221, 221, 221, 255};
    auto label = [](double t, bool log) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g",
                      log ? std::pow(10.0, t) : (std::abs(t) < 1e-12 ? 0 : t));
        return std::string(buf);
    };
    font.draw(img, p.title, left, 24, 15, black);
    for (double t : ax.ticks) {
        const double x = map_x(t);
        img.line(x, top, x, top + h, grid);
        font.draw(img, label(t, ax.log), x, top + h + 18, 12, black, Align::Centre);
    }
    for (double t : ay.ticks) {
        const double y = map_y(t);
        img.line(left, y, left + w, y, grid);
        font.draw(img, label(t, ay.log), left - 6, y + 4, 12, black, Align::Right);
    }
    img.stroke_rect(static_cast<int>(left), static_cast<int>(top), static_cast<int>(w) + 1,
                    static_cast<int>(h) + 1, black);
    font.draw(img, p.x_label + (p.log_x ? " (log)" : ""), left + w / 2, top + h + 42, 13, black,
              Align::Centre);
    // The y label is written horizontally above the axis: the CPU font draws no rotated text.
    font.draw(img, p.y_label + (p.log_y ? " (log)" : ""), 8, top - 6, 12, black);
    for (std::size_t i = 0; i < p.series.size(); ++i) {
        const auto c = series_color(i);
        const Rgba8 color{c[0], c[1], c[2], 255};
        bool have_prev = false;
        double px0 = 0, py0 = 0;
        for (const auto& [x, y] : p.series[i].points) {
            if ((p.log_x && x <= 0) || (p.log_y && y <= 0))
                continue;
            const double px = map_x(p.log_x ? std::log10(x) : x);
            const double py = map_y(p.log_y ? std::log10(y) : y);
            if (have_prev)
                img.line(px0, py0, px, py, color, 2.0);
            img.fill_rect(static_cast<int>(px) - 3, static_cast<int>(py) - 3, 7, 7, color);
            px0 = px;
            py0 = py;
            have_prev = true;
        }
        const double ly = top + 12 + 20.0 * static_cast<double>(i);
        img.fill_rect(static_cast<int>(left + w + 14), static_cast<int>(ly) - 4, 14, 4, color);
        font.draw(img, p.series[i].name, left + w + 34, ly + 1, 12, black);
    }
    img.write_png(path);
}

}  // namespace meshdiff::engine

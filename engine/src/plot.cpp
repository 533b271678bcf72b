// SPDX-License-Identifier: MIT
#include "meshdiff/engine/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace meshdiff::engine {

namespace {

std::string svg_escape(const std::string& s)
{
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}

std::string tick_text(double t, bool log)
{
    char buf[32];
    if (log) {
        const double v = std::pow(10.0, t);
        std::snprintf(buf, sizeof buf, "%g", v);
    } else {
        std::snprintf(buf, sizeof buf, "%g", std::abs(t) < 1e-12 ? 0.0 : t);
    }
    return buf;
}

}  // namespace

PlotAxis plot_axis(std::vector<double> values, bool log)
{
    PlotAxis a;
    a.log = log;
    std::vector<double> v;
    for (double x : values) {
        if (!std::isfinite(x) || (log && x <= 0))
            continue;
        v.push_back(log ? std::log10(x) : x);
    }
    if (v.empty())
        return a;
    double lo = *std::min_element(v.begin(), v.end());
    double hi = *std::max_element(v.begin(), v.end());
    if (log) {
        lo = std::floor(lo);
        hi = std::ceil(hi);
        if (hi <= lo)
            hi = lo + 1;
        for (double t = lo; t <= hi + 1e-9; t += 1) a.ticks.push_back(t);
    } else {
        if (hi <= lo) {
            const double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
            lo -= pad;
            hi += pad;
        }
        // 1-2-5 steps giving 4 to 10 ticks.
        const double raw = (hi - lo) / 5;
        const double mag = std::pow(10.0, std::floor(std::log10(raw)));
        double step = mag;
        for (double m : {1.0, 2.0, 5.0, 10.0}) {
            step = m * mag;
            if (step >= raw)
                break;
        }
        lo = std::floor(lo / step) * step;
        hi = std::ceil(hi / step) * step;
        for (double t = lo; t <= hi + step * 1e-9; t += step) a.ticks.push_back(t);
    }
    a.lo = lo;
    a.hi = hi;
    return a;
}

std::array<unsigned char, 3> series_color(std::size_t i)
{
    static constexpr std::array<std::array<unsigned char, 3>, 10> tableau = {{{31, 119, 180},
                                                                              {255, 127, 14},
                                                                              {44, 160, 44},
                                                                              {214, 39, 40},
                                                                              {148, 103, 189},
                                                                              {140, 86, 75},
                                                                              {227, 119, 194},
                                                                              {127, 127, 127},
                                                                              {188, 189, 34},
                                                                              {23, 190, 207}}};
    return tableau[i % tableau.size()];
}

PlotFrame plot_frame(const Plot& p)
{
    std::vector<double> xs, ys;
    for (const auto& s : p.series) {
        for (const auto& [x, y] : s.points) {
            xs.push_back(x);
            ys.push_back(y);
        }
    }
    PlotFrame f;
    f.x = plot_axis(xs, p.log_x);
    f.y = plot_axis(ys, p.log_y);
    const double right = 170, bottom = 60;  // tick labels below, the legend on the right
    f.w = p.width - f.left - right;
    f.h = p.height - f.top - bottom;
    return f;
}

std::string plot_svg(const Plot& p)
{
    const PlotFrame frame = plot_frame(p);
    const PlotAxis &ax = frame.x, &ay = frame.y;
    const double left = frame.left, top = frame.top, w = frame.w, h = frame.h;
    auto px = [&](double x) { return frame.map_x(p.log_x ? std::log10(x) : x); };
    auto py = [&](double y) { return frame.map_y(p.log_y ? std::log10(y) : y); };
    char buf[256];
    std::string s;
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                  "viewBox=\"0 0 %d %d\" font-family=\"DejaVu Sans, sans-serif\" "
                  "font-size=\"12\">\n",
                  p.width, p.height, p.width, p.height);
    s += buf;
    s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    std::snprintf(buf, sizeof buf, "<text x=\"%g\" y=\"22\" font-size=\"14\">", left);
    s += buf + svg_escape(p.title) + "</text>\n";
    for (double t : ax.ticks) {
        const double x = left + (t - ax.lo) / (ax.hi - ax.lo) * w;
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n"
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">",
                      x, top, x, top + h, x, top + h + 16);
        s += buf + tick_text(t, ax.log) + "</text>\n";
    }
    for (double t : ay.ticks) {
        const double y = top + h - (t - ay.lo) / (ay.hi - ay.lo) * h;
        std::snprintf(buf, sizeof buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n"
                      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">",
                      left, y, left + w, y, left - 6, y + 4);
        s += buf + tick_text(t, ay.log) + "</text>\n";
    }
    std::snprintf(buf, sizeof buf,
                  "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
                  "stroke=\"black\"/>\n<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">",
                  left, top, w, h, left + w / 2, top + h + 40);
    s += buf + svg_escape(p.x_label + (p.log_x ? " (log)" : "")) + "</text>\n";
    std::snprintf(buf, sizeof buf,
                  "<text transform=\"translate(18,%g) rotate(-90)\" text-anchor=\"middle\">",
                  top + h / 2);
    s += buf + svg_escape(p.y_label + (p.log_y ? " (log)" : "")) + "</text>\n";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
        const auto c = series_color(i);
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
        const std::string color = buf;
        std::string pts;
        for (const auto& [x, y] : p.series[i].points) {
            if ((p.log_x && x <= 0) || (p.log_y && y <= 0))
                continue;
            std::snprintf(buf, sizeof buf, "%.1f,%.1f ", px(x), py(y));
            pts += buf;
            std::snprintf(buf, sizeof buf,
                          "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\"/>\n", px(x), py(y),
                          color.c_str());
            s += buf;
        }
        s += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"2\" points=\"" + pts +
             "\"/>\n";
        std::snprintf(buf, sizeof buf,
                      "<rect x=\"%g\" y=\"%g\" width=\"14\" height=\"4\" fill=\"%s\"/>\n"
                      "<text x=\"%g\" y=\"%g\">",
                      left + w + 14, top + 10 + 20.0 * i, color.c_str(), left + w + 34,
                      top + 15 + 20.0 * i);
        s += buf + svg_escape(p.series[i].name) + "</text>\n";
    }
    return s + "</svg>\n";
}

}  // namespace meshdiff::engine

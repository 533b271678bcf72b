// SPDX-License-Identifier: MIT
#include "meshdiff/render/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace meshdiff::render {
namespace {

constexpr Rgba8 ink{30, 30, 30, 255};
constexpr Rgba8 frame{90, 90, 90, 255};

}  // namespace

std::string format_number(double v)
{
    if (v == 0) {
        return "0";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

std::vector<Tick> nice_ticks(double lo, double hi, int target)
{
    std::vector<Tick> out;
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) {
        return out;
    }
    if (hi == lo) {
        out.push_back({lo, format_number(lo)});
        return out;
    }
    const double raw = (hi - lo) / std::max(target, 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * mag;
        if (step >= raw) {
            break;
        }
    }
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (int i = 0;; ++i) {
        double v = first + i * step;
        if (v > hi + 1e-9 * step) {
            break;
        }
        // A tick that should be zero but came out as 1e-17 from rounding prints as 0.
        if (std::abs(v) < 1e-9 * step) {
            v = 0;
        }
        out.push_back({v, format_number(v)});
    }
    return out;
}

Rgba ramp_color(const std::vector<Rgba>& ramp, const MapRange& range, double v)
{
    if (ramp.empty()) {
        return {0.5f, 0.5f, 0.5f, 1};
    }
    if (ramp.size() == 1 || !(range.hi > range.lo)) {
        return ramp.front();
    }
    const double t = std::clamp((v - range.lo) / (range.hi - range.lo), 0.0, 1.0);
    const double x = t * double(ramp.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(x), ramp.size() - 2);
    const float f = static_cast<float>(x - double(i));
    const Rgba& a = ramp[i];
    const Rgba& b = ramp[i + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b),
            a.a + f * (b.a - a.a)};
}

namespace {

// One layout for the PNG and the SVG bar, so both show the same thing.
struct BarLayout
{
    double px, title_px, pad, bar_w, tick_len, line_h;
    double width;
    double bar_top, bar_bottom;  // pixel rows of the ramp, top < bottom
    double legend_top;
    double cap;  // height of a clipped end's triangle (0: none drawn)
    std::vector<Tick> ticks;
};

BarLayout layout_bar(const Font& font, const ColorBar& bar, int height, double scale)
{
    BarLayout L;
    L.px = 14 * scale;
    L.title_px = 15 * scale;
    L.pad = 10 * scale;
    L.bar_w = 22 * scale;
    L.tick_len = 6 * scale;
    L.line_h = 20 * scale;
    L.ticks = nice_ticks(bar.range.lo, bar.range.hi, 6);
    double label_w = 0;
    for (const auto& t : L.ticks) {
        label_w = std::max(label_w, font.text_width(t.label, L.px));
    }
    double w = L.pad + L.bar_w + L.tick_len + 4 * scale + label_w + L.pad;
    w = std::max(w, 2 * L.pad + font.text_width(bar.title, L.title_px));
    for (const auto& e : bar.legend) {
        w = std::max(w, 2 * L.pad + L.line_h + font.text_width(e.label, L.px));
    }
    for (const auto& n : bar.notes) {
        w = std::max(w, 2 * L.pad + font.text_width(n, L.px));
    }
    L.width = std::ceil(w);
    L.cap = L.bar_w;
    const double lines = double(bar.legend.size() + bar.notes.size());
    L.bar_top = L.pad + L.title_px * 1.2 + L.px;
    L.legend_top = height - L.pad - lines * L.line_h;
    L.bar_bottom = bar.ramp.empty() ? L.bar_top : L.legend_top - L.px;
    if (L.bar_bottom - L.bar_top < 40 * scale && !bar.ramp.empty()) {
        L.bar_bottom = L.bar_top + 40 * scale;
        L.legend_top = L.bar_bottom + L.px;
    }
    // The caps take their height from the ramp, so the ticks stay on the ramp's own rows.
    if (!bar.ramp.empty()) {
        L.bar_top += bar.clipped_high > 0 ? L.cap : 0;
        L.bar_bottom -= bar.clipped_low > 0 ? L.cap : 0;
    }
    return L;
}

double tick_y(const BarLayout& L, const MapRange& r, double v)
{
    if (!(r.hi > r.lo)) {
        return 0.5 * (L.bar_top + L.bar_bottom);
    }
    return L.bar_bottom - (v - r.lo) / (r.hi - r.lo) * (L.bar_bottom - L.bar_top);
}

}  // namespace

Image draw_color_bar(const Font& font, const ColorBar& bar, int height, double scale)
{
    const BarLayout L = layout_bar(font, bar, height, scale);
    const int h = std::max(
        height, static_cast<int>(std::ceil(L.legend_top + L.pad +
                                           (bar.legend.size() + bar.notes.size()) * L.line_h)));
    Image img(static_cast<int>(L.width), h, {255, 255, 255, 255});
    font.draw(img, bar.title, L.pad, L.pad + font.ascent(L.title_px), L.title_px, ink);
    if (!bar.ramp.empty()) {
        const int x0 = static_cast<int>(L.pad), bw = static_cast<int>(L.bar_w);
        const int y0 = static_cast<int>(L.bar_top), y1 = static_cast<int>(L.bar_bottom);
        for (int y = y0; y < y1; ++y) {
            const double t = y1 - y0 > 1 ? double(y1 - 1 - y) / double(y1 - y0 - 1) : 0.0;
            const double v = bar.range.lo + t * (bar.range.hi - bar.range.lo);
            img.fill_rect(x0, y, bw, 1, to_rgba8(ramp_color(bar.ramp, bar.range, v)));
        }
        img.stroke_rect(x0, y0, bw, y1 - y0, frame);
        // Clipped ends: a triangle in the end colour, pointing away from the ramp.
        const int cap = static_cast<int>(L.cap);
        auto triangle = [&](bool top, Rgba c) {
            for (int k = 0; k < cap; ++k) {
                const double half = 0.5 * bw * (double(k) + 0.5) / cap;
                const int y = top ? y0 - cap + k : y1 + cap - 1 - k;
                const int xa = static_cast<int>(std::lround(x0 + 0.5 * bw - half));
                const int xb = static_cast<int>(std::lround(x0 + 0.5 * bw + half));
                img.fill_rect(xa, y, std::max(1, xb - xa), 1, to_rgba8(c));
            }
            const double ty = top ? y0 - cap : y1 + cap;
            const double by = top ? y0 : y1;
            img.line(x0, by, x0 + 0.5 * bw, ty, frame, std::max(1.0, scale));
            img.line(x0 + bw, by, x0 + 0.5 * bw, ty, frame, std::max(1.0, scale));
        };
        if (bar.clipped_high > 0) {
            triangle(true, bar.ramp.back());
        }
        if (bar.clipped_low > 0) {
            triangle(false, bar.ramp.front());
        }
        for (const auto& t : L.ticks) {
            const double y = tick_y(L, bar.range, t.value);
            img.line(x0 + bw, y, x0 + bw + L.tick_len, y, ink, std::max(1.0, scale));
            font.draw(img, t.label, x0 + bw + L.tick_len + 4 * scale,
                      y + 0.5 * font.ascent(L.px) - scale, L.px, ink);
        }
    }
    double y = L.legend_top;
    for (const auto& e : bar.legend) {
        const int s = static_cast<int>(L.px);
        img.fill_rect(static_cast<int>(L.pad), static_cast<int>(y), s, s, to_rgba8(e.color));
        img.stroke_rect(static_cast<int>(L.pad), static_cast<int>(y), s, s, frame);
        font.draw(img, e.label, L.pad + L.line_h, y + font.ascent(L.px) * 0.9, L.px, ink);
        y += L.line_h;
    }
    for (const auto& n : bar.notes) {
        font.draw(img, n, L.pad, y + font.ascent(L.px) * 0.9, L.px, ink);
        y += L.line_h;
    }
    return img;
}

std::string xml_escape(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string color_bar_svg(const Font& font, const ColorBar& bar, int height)
{
    const BarLayout L = layout_bar(font, bar, height, 1.0);
    const double h = std::max<double>(
        height, L.legend_top + L.pad + double(bar.legend.size() + bar.notes.size()) * L.line_h);
    char buf[512];
    std::string s;
    auto hex = [](const Rgba& c) {
        const Rgba8 q = to_rgba8(c);
        char b[8];
        std::snprintf(b, sizeof b, "#%02x%02x%02x", q.r, q.g, q.b);
        return std::string(b);
    };
    std::snprintf(buf, sizeof buf,
                  "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
                  "viewBox=\"0 0 %g %g\" font-family=\"DejaVu Sans, sans-serif\">\n"
                  "<rect width=\"100%%\" height=\"100%%\" fill=\"#ffffff\"/>\n",
                  L.width, h, L.width, h);
    s += buf;
    std::snprintf(buf, sizeof buf, "<text x=\"%g\" y=\"%g\" font-size=\"%g\">", L.pad,
                  L.pad + font.ascent(L.title_px), L.title_px);
    s += buf + xml_escape(bar.title) + "</text>\n";
    if (!bar.ramp.empty()) {
        // One rect per ramp entry, lo at the bottom; each spans its share of the bar height.
        const double n = double(bar.ramp.size());
        const double step = (L.bar_bottom - L.bar_top) / n;
        s += "<g shape-rendering=\"crispEdges\">\n";
        for (std::size_t i = 0; i < bar.ramp.size(); ++i) {
            std::snprintf(buf, sizeof buf,
                          "<rect x=\"%g\" y=\"%.3f\" width=\"%g\" height=\"%.3f\" fill=\"%s\"/>\n",
                          L.pad, L.bar_bottom - double(i + 1) * step, L.bar_w, step * 1.02,
                          hex(bar.ramp[i]).c_str());
            s += buf;
        }
        s += "</g>\n";
        std::snprintf(buf, sizeof buf,
                      "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
                      "stroke=\"#5a5a5a\"/>\n",
                      L.pad, L.bar_top, L.bar_w, L.bar_bottom - L.bar_top);
        s += buf;
        for (const bool top : {true, false}) {
            if ((top ? bar.clipped_high : bar.clipped_low) == 0) {
                continue;
            }
            const double by = top ? L.bar_top : L.bar_bottom;
            const double ty = top ? by - L.cap : by + L.cap;
            std::snprintf(
                buf, sizeof buf,
                "<polygon points=\"%g,%g %g,%g %g,%g\" fill=\"%s\" stroke=\"#5a5a5a\"/>\n", L.pad,
                by, L.pad + L.bar_w, by, L.pad + 0.5 * L.bar_w, ty,
                hex(top ? bar.ramp.back() : bar.ramp.front()).c_str());
            s += buf;
        }
        for (const auto& t : L.ticks) {
            const double y = tick_y(L, bar.range, t.value);
            std::snprintf(buf, sizeof buf,
                          "<line x1=\"%g\" y1=\"%.3f\" x2=\"%g\" y2=\"%.3f\" stroke=\"#1e1e1e\"/>\n"
                          "<text x=\"%g\" y=\"%.3f\" font-size=\"%g\" "
                          "dominant-baseline=\"middle\">",
                          L.pad + L.bar_w, y, L.pad + L.bar_w + L.tick_len, y,
                          L.pad + L.bar_w + L.tick_len + 4, y, L.px);
            s += buf + xml_escape(t.label) + "</text>\n";
        }
    }
    double y = L.legend_top;
    for (const auto& e : bar.legend) {
        std::snprintf(buf, sizeof buf,
                      "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"%s\" "
                      "stroke=\"#5a5a5a\"/>\n<text x=\"%g\" y=\"%g\" font-size=\"%g\">",
                      L.pad, y, L.px, L.px, hex(e.color).c_str(), L.pad + L.line_h,
                      y + font.ascent(L.px) * 0.9, L.px);
        s += buf + xml_escape(e.label) + "</text>\n";
        y += L.line_h;
    }
    for (const auto& note : bar.notes) {
        std::snprintf(buf, sizeof buf, "<text x=\"%g\" y=\"%g\" font-size=\"%g\">", L.pad,
                      y + font.ascent(L.px) * 0.9, L.px);
        s += buf + xml_escape(note) + "</text>\n";
        y += L.line_h;
    }
    s += "</svg>\n";
    return s;
}

Image draw_histogram(const Font& font, const Histogram& h, const ColorBar& colors,
                     const std::string& title, int width, int height, double scale)
{
    Image img(width, height, {255, 255, 255, 255});
    const double px = 14 * scale;
    const double left = 16 * scale + px * 4, right = 16 * scale;
    const double top = 16 * scale + px * 1.6, bottom = 14 * scale + px * 3;
    font.draw(img, title, width / 2.0, 12 * scale + font.ascent(px * 1.07), px * 1.07, ink,
              Align::Centre);
    const double x0 = left, x1 = width - right, y0 = top, y1 = height - bottom;
    if (h.edges.size() < 2 || h.counts.empty() || x1 <= x0 + 10 || y1 <= y0 + 10) {
        font.draw(img, "no finite values", width / 2.0, height / 2.0, px, ink, Align::Centre);
        return img;
    }
    const double lo = h.edges.front(), hi = h.edges.back();
    const std::size_t max_count = *std::max_element(h.counts.begin(), h.counts.end());
    auto xpix = [&](double v) { return hi > lo ? x0 + (v - lo) / (hi - lo) * (x1 - x0) : x0; };
    auto ypix = [&](double c) { return max_count ? y1 - c / double(max_count) * (y1 - y0) : y1; };
    for (std::size_t i = 0; i < h.counts.size(); ++i) {
        const double a =
            hi > lo ? xpix(h.edges[i]) : x0 + double(i) / double(h.counts.size()) * (x1 - x0);
        const double b = hi > lo ? xpix(h.edges[i + 1])
                                 : x0 + double(i + 1) / double(h.counts.size()) * (x1 - x0);
        const double top_y = ypix(double(h.counts[i]));
        const Rgba c = ramp_color(colors.ramp, colors.range, 0.5 * (h.edges[i] + h.edges[i + 1]));
        const int ia = static_cast<int>(std::lround(a)), ib = static_cast<int>(std::lround(b));
        const int it = static_cast<int>(std::lround(top_y));
        img.fill_rect(ia, it, std::max(ib - ia, 1), static_cast<int>(std::lround(y1)) - it,
                      to_rgba8(c));
    }
    img.line(x0, y1, x1, y1, ink, scale);
    img.line(x0, y0, x0, y1, ink, scale);
    for (const auto& t : nice_ticks(lo, hi, 6)) {
        const double x = xpix(t.value);
        img.line(x, y1, x, y1 + 5 * scale, ink, scale);
        font.draw(img, t.label, x, y1 + 7 * scale + font.ascent(px), px, ink, Align::Centre);
    }
    for (const auto& t : nice_ticks(0, double(max_count), 5)) {
        if (t.value != std::floor(t.value)) {
            continue;  // counts are integers
        }
        const double y = ypix(t.value);
        img.line(x0 - 5 * scale, y, x0, y, ink, scale);
        font.draw(img, t.label, x0 - 8 * scale, y + 0.5 * font.ascent(px), px, ink, Align::Right);
    }
    font.draw(img, colors.title, (x0 + x1) / 2, height - 8 * scale, px, ink, Align::Centre);
    return img;
}

std::string histogram_csv(const Histogram& h)
{
    std::string out = "bin,lower,upper,count\n";
    char buf[128];
    for (std::size_t i = 0; i < h.counts.size() && i + 1 < h.edges.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%zu\n", i, h.edges[i], h.edges[i + 1],
                      h.counts[i]);
        out += buf;
    }
    return out;
}

}  // namespace meshdiff::render

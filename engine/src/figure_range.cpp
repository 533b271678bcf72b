// SPDX-License-Identifier: MIT
#include "meshdiff/engine/figure_range.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "meshdiff/errors.h"
#include "meshdiff/stats.h"

namespace meshdiff::engine {

namespace {

bool number(std::string_view text, double& out)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

[[noreturn]] void bad(std::string_view text, const std::string& why)
{
    throw ParamError("range '" + std::string(text) + "': " + why +
                     "; expected clip:P (the default clip:99), data, percentile:P or "
                     "fixed:LO,HI");
}

std::string ordinal(double p)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", p);
    std::string s = buf;
    const bool teen = p == std::rint(p) && static_cast<long>(p) % 100 / 10 == 1;
    const long last = p == std::rint(p) ? static_cast<long>(p) % 10 : -1;
    return s + (teen || last < 1 || last > 3 ? "th" : last == 1 ? "st" : last == 2 ? "nd" : "rd");
}

}  // namespace

RangeRule parse_range_rule(std::string_view text)
{
    RangeRule r;
    if (text == "data") {
        r.kind = RangeRule::Kind::Data;
        return r;
    }
    const auto colon = text.find(':');
    const std::string_view head = text.substr(0, colon);
    const std::string_view rest = colon == std::string_view::npos ? "" : text.substr(colon + 1);
    if (head == "clip" || head == "percentile") {
        double p = 0;
        if (!number(rest, p)) {
            bad(text, "P must be a number");
        }
        if (head == "clip" && !(p > 50 && p <= 100)) {
            bad(text, "clip:P needs 50 < P <= 100");
        }
        if (head == "percentile" && !(p >= 0 && p < 50)) {
            bad(text, "percentile:P needs 0 <= P < 50");
        }
        r.kind = head == "clip" ? RangeRule::Kind::Clip : RangeRule::Kind::Percentile;
        r.p = p;
        return r;
    }
    if (head == "fixed") {
        const auto comma = rest.find(',');
        if (comma == std::string_view::npos || !number(rest.substr(0, comma), r.lo) ||
            !number(rest.substr(comma + 1), r.hi) || !(r.lo < r.hi)) {
            bad(text, "fixed:LO,HI needs two finite numbers with LO < HI");
        }
        r.kind = RangeRule::Kind::Fixed;
        return r;
    }
    bad(text, "unknown rule");
}

std::string format_range_rule(const RangeRule& r)
{
    char buf[96];
    switch (r.kind) {
        case RangeRule::Kind::Clip:
            std::snprintf(buf, sizeof buf, "clip:%g", r.p);
            return buf;
        case RangeRule::Kind::Data:
            return "data";
        case RangeRule::Kind::Percentile:
            std::snprintf(buf, sizeof buf, "percentile:%g", r.p);
            return buf;
        case RangeRule::Kind::Fixed:
            std::snprintf(buf, sizeof buf, "fixed:%.17g,%.17g", r.lo, r.hi);
            return buf;
    }
    return "data";
}

FigureRange pooled_range(const std::vector<const std::vector<double>*>& fields,
                         const RangeRule& rule, double overflow_threshold)
{
    FigureRange out;
    out.rule = rule;
    std::vector<double> valid;
    std::size_t n = 0;
    for (const auto* f : fields) {
        n += f->size();
    }
    valid.reserve(n);
    for (const auto* f : fields) {
        for (const double v : *f) {
            if (std::isfinite(v) && std::fabs(v) <= overflow_threshold) {
                valid.push_back(v);
            } else {
                ++out.left_out;
            }
        }
    }
    if (valid.empty()) {
        return out;
    }
    out.empty = false;
    const auto [mn, mx] = std::minmax_element(valid.begin(), valid.end());
    double lo = *mn, hi = *mx;
    out.is_signed = lo < 0;
    switch (rule.kind) {
        case RangeRule::Kind::Data:
            if (out.is_signed) {
                hi = std::max(-lo, hi);
                lo = -hi;
            }
            break;
        case RangeRule::Kind::Clip:
            if (out.is_signed) {
                for (double& v : valid) {
                    v = std::fabs(v);
                }
                hi = quantile(valid, rule.p / 100);
                lo = -hi;
            } else {
                hi = quantile(valid, rule.p / 100);
            }
            break;
        case RangeRule::Kind::Percentile:
            lo = quantile(valid, rule.p / 100);
            hi = quantile(valid, (100 - rule.p) / 100);
            break;
        case RangeRule::Kind::Fixed:
            lo = rule.lo;
            hi = rule.hi;
            break;
    }
    if (!(hi > lo)) {
        // Most values equal (the percentile fell on the minimum): up to the next larger value,
        // else (a constant field) one unit.
        double next = std::numeric_limits<double>::infinity();
        for (const auto* f : fields) {
            for (const double v : *f) {
                if (std::isfinite(v) && std::fabs(v) <= overflow_threshold && v > lo) {
                    next = std::min(next, v);
                }
            }
        }
        hi = std::isfinite(next) && rule.kind != RangeRule::Kind::Fixed ? next : lo + 1;
    }
    out.range = {lo, hi};
    for (const auto* f : fields) {
        for (const double v : *f) {
            if (std::isfinite(v) && std::fabs(v) <= overflow_threshold) {
                out.below += v < lo ? 1 : 0;
                out.above += v > hi ? 1 : 0;
            }
        }
    }
    return out;
}

std::string fixed_range_text(const MapRange& range)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "fixed:%.17g,%.17g", range.lo, range.hi);
    return buf;
}

std::string describe_range(const FigureRange& r)
{
    std::string s;
    switch (r.rule.kind) {
        case RangeRule::Kind::Clip:
            s = std::string(r.is_signed ? "symmetric, up to the " : "up to the ") +
                ordinal(r.rule.p) + " percentile of the" +
                (r.is_signed ? " magnitudes" : " values");
            break;
        case RangeRule::Kind::Data:
            s = "the full range of the values (the paper's dynamic scaling)";
            break;
        case RangeRule::Kind::Percentile:
            s = "from the " + ordinal(r.rule.p) + " to the " + ordinal(100 - r.rule.p) +
                " percentile of the values";
            break;
        case RangeRule::Kind::Fixed:
            s = "fixed by hand";
            break;
    }
    std::vector<std::string> notes;
    if (r.above > 0) {
        notes.push_back(std::to_string(r.above) + " above it, in the top colour");
    }
    if (r.below > 0) {
        notes.push_back(std::to_string(r.below) + " below it, in the bottom colour");
    }
    if (r.rule.kind != RangeRule::Kind::Data && (r.above > 0 || r.below > 0)) {
        notes.push_back("range rule `data` for the full range");
    }
    if (!notes.empty()) {
        s += " (";
        for (std::size_t i = 0; i < notes.size(); ++i) {
            s += (i ? "; " : "") + notes[i];
        }
        s += ")";
    }
    return s;
}

bool takes_range(const ComponentInfo& mapping)
{
    return std::any_of(mapping.params.begin(), mapping.params.end(),
                       [](const ParamSpec& p) { return p.key == "range"; });
}

bool use_figure_range(const ComponentInfo& mapping, const FigureRange& range,
                      ParamOverrides& overrides)
{
    const bool user_range = overrides.count(mapping.id + ".range") > 0 ||
                            overrides.count(std::string(mapping.short_name()) + ".range") > 0;
    if (user_range || range.empty || !takes_range(mapping)) {
        return false;
    }
    overrides[mapping.id + ".range"] = fixed_range_text(range.range);
    return true;
}

void mark_clipped(render::ColorBar& bar, const FigureRange& range)
{
    auto vertices = [](std::size_t n) {
        return std::to_string(n) + (n == 1 ? " vertex" : " vertices");
    };
    bar.clipped_high = range.above;
    bar.clipped_low = range.below;
    if (range.above > 0) {
        bar.notes.push_back(vertices(range.above) + " above " +
                            render::format_number(range.range.hi) + " (top cap)");
    }
    if (range.below > 0) {
        bar.notes.push_back(vertices(range.below) + " below " +
                            render::format_number(range.range.lo) + " (bottom cap)");
    }
}

}  // namespace meshdiff::engine

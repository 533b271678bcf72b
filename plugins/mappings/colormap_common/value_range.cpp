// SPDX-License-Identifier: MIT
#include "value_range.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "meshdiff/errors.h"
#include "meshdiff/stats.h"

namespace meshdiff::mapping {
namespace {

[[noreturn]] void range_fail(std::string_view text, const std::string& why)
{
    throw ParamError("range: '" + std::string(text) + "' " + why +
                     " (expected data, fixed:LO,HI or percentile:P)");
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

//! A whole string that is one finite number.
bool parse_number(std::string_view s, double& out)
{
    s = trim(s);
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
    }
    if (s.empty()) {
        return false;
    }
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(out);
}

std::string format_number(double v)
{
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, ec == std::errc{} ? end : buf);
}

}  // namespace

RangeSpec parse_range(std::string_view text)
{
    const std::string_view t = trim(text);
    RangeSpec spec;
    if (t == "data") {
        return spec;
    }
    const auto colon = t.find(':');
    if (colon == std::string_view::npos) {
        range_fail(text, "is not a range");
    }
    const std::string_view mode = trim(t.substr(0, colon));
    const std::string_view rest = t.substr(colon + 1);
    if (mode == "fixed") {
        const auto comma = rest.find(',');
        if (comma == std::string_view::npos ||
            rest.find(',', comma + 1) != std::string_view::npos) {
            range_fail(text, "needs exactly two numbers LO,HI");
        }
        spec.mode = RangeSpec::Mode::Fixed;
        if (!parse_number(rest.substr(0, comma), spec.lo) ||
            !parse_number(rest.substr(comma + 1), spec.hi)) {
            range_fail(text, "has a LO or HI that is not a finite number");
        }
        if (!(spec.lo < spec.hi)) {
            range_fail(text, "needs LO < HI");
        }
        return spec;
    }
    if (mode == "percentile") {
        spec.mode = RangeSpec::Mode::Percentile;
        if (!parse_number(rest, spec.percent)) {
            range_fail(text, "has a P that is not a finite number");
        }
        if (spec.percent < 0 || spec.percent >= 50) {
            range_fail(text, "needs 0 <= P < 50");
        }
        return spec;
    }
    range_fail(text, "has an unknown mode '" + std::string(mode) + "'");
}

std::string format_range(const RangeSpec& spec)
{
    switch (spec.mode) {
        case RangeSpec::Mode::Data:
            return "data";
        case RangeSpec::Mode::Fixed:
            return "fixed:" + format_number(spec.lo) + "," + format_number(spec.hi);
        case RangeSpec::Mode::Percentile:
            return "percentile:" + format_number(spec.percent);
    }
    return "data";
}

MapRange resolve_range(const std::vector<double>& values, const RangeSpec& spec, bool centre,
                       double overflow_threshold)
{
    MapRange r{0, 1};
    if (spec.mode == RangeSpec::Mode::Fixed) {
        r = {spec.lo, spec.hi};
    } else {
        std::vector<double> valid;
        valid.reserve(values.size());
        for (double v : values) {
            if (is_valid_value(v, overflow_threshold)) {
                valid.push_back(v);
            }
        }
        if (!valid.empty()) {
            std::sort(valid.begin(), valid.end());
            if (spec.mode == RangeSpec::Mode::Data) {
                r = {valid.front(), valid.back()};
            } else {
                r = {quantile_sorted(valid, spec.percent / 100),
                     quantile_sorted(valid, 1 - spec.percent / 100)};
            }
        } else if (centre) {
            r = {-1, 1};
        }
    }
    if (centre) {
        const double m = std::max(std::abs(r.lo), std::abs(r.hi));
        r = {-m, m};
    }
    return r;
}

double normalize(double v, const MapRange& range, bool centred)
{
    if (range.hi > range.lo) {
        return std::clamp((v - range.lo) / (range.hi - range.lo), 0.0, 1.0);
    }
    if (v < range.lo) {
        return 0;
    }
    if (v > range.hi) {
        return 1;
    }
    return centred ? 0.5 : 0.0;
}

}  // namespace meshdiff::mapping

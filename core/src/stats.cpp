// SPDX-License-Identifier: MIT
#include "meshdiff/stats.h"

#include <algorithm>
#include <cmath>

#include "meshdiff/errors.h"

namespace meshdiff {

namespace {

//! The q-quantile of n ordered values whose order statistics at floor(q (n − 1)) and the next
//! rank are a and b: linear between them (the "type 7" rule of R and numpy).
double interpolate(double q, std::size_t n, double a, double b)
{
    const double pos = q * static_cast<double>(n - 1);
    return a + (pos - std::floor(pos)) * (b - a);
}

//! The rank of the lower order statistic of the q-quantile of n values.
std::size_t lower_rank(double q, std::size_t n)
{
    return static_cast<std::size_t>(std::floor(q * static_cast<double>(n - 1)));
}

}  // namespace

double quantile_sorted(const std::vector<double>& sorted, double q)
{
    const std::size_t lo = lower_rank(q, sorted.size());
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return interpolate(q, sorted.size(), sorted[lo], sorted[hi]);
}

namespace {

//! Kahan's compensated sum: the error stays below 2ε·Σ|v| whatever the count (a plain double
//! sum can lose n·ε·Σ|v|), so millions of values keep every digit of the mean; about 4× faster
//! than the long double sums it replaces. Not reassociated: the project builds without
//! -ffast-math.
struct KahanSum
{
    double sum = 0, carry = 0;
    void add(double v)
    {
        const double y = v - carry;
        const double t = sum + y;
        carry = (t - sum) - y;
        sum = t;
    }
};

//! One order statistic wanted: the value of rank `rank` (its index in an ascending sort).
struct RankRequest
{
    std::size_t rank;
    double* out;
};

//! \brief Writes the value of each requested rank of `v` to its `out`, without sorting.
//! \pre every value of v lies in [lo, hi]; every rank < v.size().
//!
//! One pass counts the values in 4096 equal-width bins over [lo, hi]: bin(x) = floor((x − lo) ·
//! 4096 / (hi − lo)) never decreases as x grows, so every value of a bin is >= every value of
//! the bins before it, and a rank lands in the bin where the running count passes it. A second
//! pass copies out the few bins that hold a wanted rank, with their own min and max, and each
//! copy is searched the same way: a heavy-tailed field (curvature near a needle triangle) whose
//! bulk falls into one bin is spread over 4096 bins of that bin's own range one level down.
//! Small copies go to nth_element. About 2 passes over the values and a few short ones, where
//! selecting in the whole field took 1.55 passes of nth_element at 3-4 times the work per value.
void select_ranks(std::vector<double>& v, double lo, double hi,
                  const std::vector<RankRequest>& requests)
{
    if (!(hi > lo)) {
        for (const RankRequest& r : requests) {
            *r.out = lo;  // every value is lo
        }
        return;
    }
    constexpr std::size_t n_bins = 4096;
    const double range = hi - lo, scale = static_cast<double>(n_bins) / range;
    // Few values, or a range beyond the double range or so small that the scale overflows.
    if (v.size() <= 4 * n_bins || !(range < HUGE_VAL) || !(scale < HUGE_VAL)) {
        for (const RankRequest& r : requests) {
            const auto at = v.begin() + static_cast<std::ptrdiff_t>(r.rank);
            std::nth_element(v.begin(), at, v.end());
            *r.out = *at;
        }
        return;
    }
    auto bin_of = [&](double x) {
        const double t = (x - lo) * scale;  // >= 0 and finite: x - lo <= range
        return t < static_cast<double>(n_bins) ? static_cast<std::size_t>(t) : n_bins - 1;
    };
    std::vector<std::size_t> count(n_bins, 0);
    for (double x : v) {
        ++count[bin_of(x)];
    }
    // Each request moves to its bin, with its rank inside that bin; one copy per distinct bin.
    struct Part
    {
        std::vector<double> values;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        std::vector<RankRequest> requests;
    };
    std::vector<int> slot(n_bins, -1);
    std::vector<Part> parts;
    for (const RankRequest& r : requests) {
        std::size_t below = 0, b = 0;
        while (below + count[b] <= r.rank) {
            below += count[b++];
        }
        if (slot[b] < 0) {
            slot[b] = static_cast<int>(parts.size());
            parts.emplace_back();
            parts.back().values.reserve(count[b]);
        }
        parts[static_cast<std::size_t>(slot[b])].requests.push_back({r.rank - below, r.out});
    }
    for (double x : v) {
        const int k = slot[bin_of(x)];
        if (k >= 0) {
            Part& part = parts[static_cast<std::size_t>(k)];
            part.values.push_back(x);
            part.lo = std::min(part.lo, x);
            part.hi = std::max(part.hi, x);
        }
    }
    for (Part& part : parts) {
        select_ranks(part.values, part.lo, part.hi, part.requests);
    }
}

//! The work of summarize: `kept` is read in its order and becomes its finite, in-range values
//! (compacted in place: each value is read before anything is written at its index or after).
Stats summarize_in_place(std::vector<double>& kept, const std::vector<double>& weights,
                         double overflow_threshold, int bins)
{
    if (!weights.empty() && weights.size() != kept.size()) {
        throw InvalidInputError("summarize: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(kept.size()) + " values");
    }
    if (bins < 1) {
        throw InvalidInputError("summarize: bins must be >= 1");
    }
    Stats s;
    const std::size_t n_values = kept.size();
    // Powers of two (exact) that keep every sum inside the double range: 1 unless a kept value
    // or a weight is beyond 2^400 (only possible with a raised overflow threshold, or weights
    // of a mesh whose area nears the range).
    auto scale_for = [](double largest) {
        return largest > 0x1p400 && largest < HUGE_VAL ? std::ldexp(1.0, -std::ilogb(largest))
                                                       : 1.0;
    };
    double v_largest = 0, w_largest = 0;
    if (overflow_threshold > 0x1p400) {
        for (double v : kept) {
            if (std::isfinite(v) && std::abs(v) <= overflow_threshold) {
                v_largest = std::max(v_largest, std::abs(v));
            }
        }
    }
    for (double w : weights) {
        w_largest = std::max(w_largest, w);
    }
    const double vs = scale_for(v_largest), ws = scale_for(w_largest);
    std::size_t n_kept = 0;
    KahanSum sum, sum_sq, wsum, wvsum;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < n_values; ++i) {
        const double v = kept[i];
        if (!std::isfinite(v)) {
            ++s.nonfinite;
            continue;
        }
        if (std::abs(v) > overflow_threshold) {
            ++s.overflow;
            continue;
        }
        kept[n_kept++] = v;
        const double x = v * vs;
        sum.add(x);
        sum_sq.add(x * x);
        const double w = weights.empty() ? 1.0 : weights[i] * ws;
        wsum.add(w);
        wvsum.add(w * x);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    kept.resize(n_kept);
    s.count = kept.size();
    if (kept.empty()) {
        s.histogram.edges = {0.0, 0.0};
        s.histogram.counts = {0};
        return s;
    }
    const auto n = static_cast<double>(kept.size());
    const double mean_scaled = sum.sum / n;
    s.mean = mean_scaled / vs;
    s.rms = std::sqrt(sum_sq.sum / n) / vs;
    s.min = lo;
    s.max = hi;
    s.area_weighted_mean = wsum.sum > 0 ? wvsum.sum / wsum.sum / vs : s.mean;

    s.histogram.edges.resize(static_cast<std::size_t>(bins) + 1);
    for (int b = 0; b <= bins; ++b) {
        s.histogram.edges[static_cast<std::size_t>(b)] = s.min + (s.max - s.min) * b / bins;
    }
    s.histogram.edges.back() = s.max;
    s.histogram.counts.assign(static_cast<std::size_t>(bins), 0);
    const double width = (s.max - s.min) / bins;
    KahanSum var;
    for (double v : kept) {
        const double d = v * vs - mean_scaled;
        var.add(d * d);
        std::size_t b = width > 0 ? static_cast<std::size_t>((v - s.min) / width) : 0;
        b = std::min(b, static_cast<std::size_t>(bins - 1));
        ++s.histogram.counts[b];
    }
    s.stddev = std::sqrt(var.sum / n) / vs;  // population standard deviation

    // Quantiles by the rule of quantile_sorted, from the two order statistics around each.
    const double qs[3] = {0.5, 0.95, 0.99};
    double* quantile[3] = {&s.median, &s.p95, &s.p99};
    double at[3][2];
    std::vector<RankRequest> requests;
    for (int k = 0; k < 3; ++k) {
        const std::size_t r = lower_rank(qs[k], kept.size());
        requests.push_back({r, &at[k][0]});
        requests.push_back({std::min(r + 1, kept.size() - 1), &at[k][1]});
    }
    select_ranks(kept, s.min, s.max, requests);
    for (int k = 0; k < 3; ++k) {
        *quantile[k] = interpolate(qs[k], kept.size(), at[k][0], at[k][1]);
    }
    return s;
}

}  // namespace

double quantile(std::vector<double>& values, double q)
{
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const std::size_t r = lower_rank(q, values.size());
    double a = 0, b = 0;
    select_ranks(values, *lo, *hi, {{r, &a}, {std::min(r + 1, values.size() - 1), &b}});
    return interpolate(q, values.size(), a, b);
}

Stats summarize(const std::vector<double>& values, const std::vector<double>& weights,
                double overflow_threshold, int bins)
{
    std::vector<double> kept = values;
    return summarize_in_place(kept, weights, overflow_threshold, bins);
}

Stats summarize(std::vector<double>&& values, const std::vector<double>& weights,
                double overflow_threshold, int bins)
{
    std::vector<double> kept = std::move(values);
    return summarize_in_place(kept, weights, overflow_threshold, bins);
}

}  // namespace meshdiff

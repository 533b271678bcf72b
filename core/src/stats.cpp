// SPDX-License-Identifier: MIT
#include "meshdiff/stats.h"

#include <algorithm>
#include <cmath>

#include "meshdiff/errors.h"

namespace meshdiff {

double quantile_sorted(const std::vector<double>& sorted, double q)
{
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

namespace {

// The q-quantile by selection instead of a full sort (linear time; same rule as
// quantile_sorted), looking only at v[first, end): the caller guarantees that the order
// statistics it needs lie there, i.e. everything before `first` is <= everything from it on
// (true after an earlier selection at first - 1). Reorders that range.
double quantile_select(std::vector<double>& v, std::size_t first, double q)
{
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    // A rank at or before `first` is already in place (small inputs: equal ranks).
    const auto begin = v.begin() + static_cast<std::ptrdiff_t>(std::min(first, lo));
    std::nth_element(begin, v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
    const double a = v[lo];
    if (lo + 1 >= v.size()) {
        return a;
    }
    const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
    return a + (pos - static_cast<double>(lo)) * (b - a);
}

std::size_t rank_of(std::size_t n, double q)
{
    return static_cast<std::size_t>(std::floor(q * static_cast<double>(n - 1)));
}

}  // namespace

namespace {

//! The work of summarize: `kept` is read in its order and becomes its finite, in-range values
//! (compacted in place: each value is read before anything is written at its index or after,
//! then reordered by the quantile selections).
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
    std::size_t n_kept = 0;
    // Kahan-free but stable enough: sums in long double keep 1e-15 relative on millions of values.
    long double sum = 0, sum_sq = 0, wsum = 0, wvsum = 0;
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
        sum += v;
        sum_sq += static_cast<long double>(v) * v;
        const double w = weights.empty() ? 1.0 : weights[i];
        wsum += w;
        wvsum += static_cast<long double>(w) * v;
    }
    kept.resize(n_kept);
    s.count = kept.size();
    if (kept.empty()) {
        s.histogram.edges = {0.0, 0.0};
        s.histogram.counts = {0};
        return s;
    }
    const auto n = static_cast<long double>(kept.size());
    s.mean = static_cast<double>(sum / n);
    s.rms = static_cast<double>(std::sqrt(sum_sq / n));
    long double var = 0;
    for (double v : kept) {
        var += (v - static_cast<long double>(s.mean)) * (v - static_cast<long double>(s.mean));
    }
    s.stddev = static_cast<double>(std::sqrt(var / n));  // population standard deviation
    s.area_weighted_mean = wsum > 0 ? static_cast<double>(wvsum / wsum) : s.mean;
    const auto [lo, hi] = std::minmax_element(kept.begin(), kept.end());
    s.min = *lo;
    s.max = *hi;
    // Each selection leaves the larger values after its rank, so the next, higher quantile
    // only searches those: about 1.55 passes over the values instead of 3.
    s.median = quantile_select(kept, 0, 0.5);
    s.p95 = quantile_select(kept, rank_of(kept.size(), 0.5) + 1, 0.95);
    s.p99 = quantile_select(kept, rank_of(kept.size(), 0.95) + 1, 0.99);

    s.histogram.edges.resize(static_cast<std::size_t>(bins) + 1);
    for (int b = 0; b <= bins; ++b) {
        s.histogram.edges[static_cast<std::size_t>(b)] = s.min + (s.max - s.min) * b / bins;
    }
    s.histogram.edges.back() = s.max;
    s.histogram.counts.assign(static_cast<std::size_t>(bins), 0);
    const double width = (s.max - s.min) / bins;
    for (double v : kept) {
        std::size_t b = width > 0 ? static_cast<std::size_t>((v - s.min) / width) : 0;
        b = std::min(b, static_cast<std::size_t>(bins - 1));
        ++s.histogram.counts[b];
    }
    return s;
}

}  // namespace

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

// SPDX-License-Identifier: MIT
#include "meshdiff/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <random>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"

using namespace meshdiff;

TEST(Stats, KnownSmallSample)
{
    const auto s = summarize({4, 1, 3, 2, 5});
    EXPECT_EQ(s.count, 5u);
    EXPECT_EQ(s.min, 1);
    EXPECT_EQ(s.max, 5);
    EXPECT_DOUBLE_EQ(s.mean, 3);
    EXPECT_DOUBLE_EQ(s.rms, std::sqrt(11.0));
    EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(s.median, 3);
    EXPECT_DOUBLE_EQ(s.p95, 4.8);  // type 7: 1 + 0.95 * 4 = 4.8
    EXPECT_DOUBLE_EQ(s.area_weighted_mean, 3);
}

TEST(Stats, OverflowAndNonFiniteAreCountedAndExcluded)
{
    const double inf = std::numeric_limits<double>::infinity();
    const auto s = summarize({1, 2, 3, 5e10, -4e10, inf, std::nan("")});
    EXPECT_EQ(s.count, 3u);
    EXPECT_EQ(s.overflow, 2u);
    EXPECT_EQ(s.nonfinite, 2u);
    EXPECT_DOUBLE_EQ(s.mean, 2);
    EXPECT_EQ(s.max, 3);
}

TEST(Stats, AreaWeightedMean)
{
    const auto s = summarize({1, 3}, {3, 1});
    EXPECT_DOUBLE_EQ(s.area_weighted_mean, 1.5);
    EXPECT_DOUBLE_EQ(s.mean, 2);
    EXPECT_THROW(summarize({1, 2}, {1}), InvalidInputError);
}

TEST(Stats, HistogramCoversEveryValueOnce)
{
    std::vector<double> v;
    for (int i = 0; i <= 1000; ++i) {
        v.push_back(i / 1000.0);
    }
    const auto s = summarize(v, {}, default_overflow_threshold, 10);
    ASSERT_EQ(s.histogram.edges.size(), 11u);
    EXPECT_EQ(s.histogram.edges.front(), 0.0);
    EXPECT_EQ(s.histogram.edges.back(), 1.0);
    std::size_t total = 0;
    for (auto c : s.histogram.counts) {
        total += c;
    }
    EXPECT_EQ(total, v.size());
    EXPECT_EQ(s.histogram.counts.back(), 101u);  // [0.9, 1.0] closed on the right
}

TEST(Stats, EmptyAndConstant)
{
    EXPECT_EQ(summarize({}).count, 0u);
    const auto c = summarize({2, 2, 2});
    EXPECT_EQ(c.stddev, 0);
    EXPECT_EQ(c.histogram.counts[0], 3u);
}

TEST(Stats, QuantilesEqualThoseOfAFullSortAtEverySize)
{
    // The selections reuse each other's partitions; a full sort is the independent answer.
    std::uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 40) / static_cast<double>(1ull << 24);
    };
    for (std::size_t n : {1, 2, 3, 4, 5, 7, 19, 20, 21, 99, 100, 101, 1000, 4097}) {
        std::vector<double> v(n);
        for (double& x : v) {
            x = std::floor(next() * 50);  // with ties
        }
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        const auto s = summarize(v);
        EXPECT_EQ(s.median, quantile_sorted(sorted, 0.5)) << n;
        EXPECT_EQ(s.p95, quantile_sorted(sorted, 0.95)) << n;
        EXPECT_EQ(s.p99, quantile_sorted(sorted, 0.99)) << n;
    }
}

TEST(Stats, QuantilesOfLargeTiedNarrowAndWideFieldsEqualAFullSort)
{
    // The selection bins the values first: fields where most values share a bin (heavy tails,
    // several scales), where the range is a few ulps, or where it spans the double range must
    // still give a full sort's order statistics.
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    const double inf = std::numeric_limits<double>::infinity();
    std::normal_distribution<double> g(0, 1);
    std::vector<std::vector<double>> fields(6, std::vector<double>(100003));
    for (std::size_t i = 0; i < fields[0].size(); ++i) {
        // heavy tails: the bulk falls in one bin of the whole range, then in many of its own
        fields[4][i] = u(rng) < 0.001 ? 1e9 * g(rng) : g(rng);
        // three scales, three levels of bins
        fields[5][i] = i % 997 == 0 ? 1e12 * g(rng) : i % 89 == 0 ? 1e6 * g(rng) : g(rng);
        fields[0][i] = u(rng) * u(rng);                         // smooth, skewed
        fields[1][i] = i % 10 == 0 ? u(rng) : 0.0;              // 90% zeros
        fields[2][i] = 1.0 + std::floor(u(rng) * 7) * 0x1p-52;  // 7 neighbouring doubles
        fields[3][i] = (u(rng) - 0.5) * 1e308 * (i % 3 == 0 ? 1.0 : 1e-300);  // wide
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
        std::vector<double> sorted = fields[k];
        std::sort(sorted.begin(), sorted.end());
        const auto s = summarize(fields[k], {}, inf);
        EXPECT_EQ(s.median, quantile_sorted(sorted, 0.5)) << k;
        EXPECT_EQ(s.p95, quantile_sorted(sorted, 0.95)) << k;
        EXPECT_EQ(s.p99, quantile_sorted(sorted, 0.99)) << k;
        EXPECT_EQ(s.min, sorted.front()) << k;
        EXPECT_EQ(s.max, sorted.back()) << k;
    }
}

TEST(Stats, SumsKeepEveryDigitOverMillionsOfValuesAndStayInRange)
{
    // 0.1 a million times: a plain double sum drifts by ~1e-12 relative; the compensated sums
    // give the mean exactly and a zero spread.
    const auto s = summarize(std::vector<double>(1000000, 0.1));
    EXPECT_EQ(s.mean, 0.1);
    EXPECT_EQ(s.stddev, 0.0);
    EXPECT_DOUBLE_EQ(s.rms, 0.1);
    EXPECT_EQ(s.area_weighted_mean, 0.1);
    // Values and weights whose squares and products leave the double range: the sums are
    // scaled, not infinite.
    const double inf = std::numeric_limits<double>::infinity();
    const auto big = summarize({1e300, -1e300, 3e300}, {1e300, 1e300, 2e300}, inf);
    EXPECT_DOUBLE_EQ(big.mean, 1e300);
    EXPECT_DOUBLE_EQ(big.rms, std::sqrt(11.0 / 3.0) * 1e300);
    EXPECT_DOUBLE_EQ(big.stddev, std::sqrt(8.0 / 3.0) * 1e300);
    EXPECT_DOUBLE_EQ(big.area_weighted_mean, 1.5e300);  // (1 - 1 + 6) / 4
}

TEST(Stats, SummarizingInPlaceGivesTheSameStatsAsACopy)
{
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 3.0);
    for (const std::size_t n : {1u, 2u, 7u, 100u, 4097u}) {
        std::vector<double> v(n), w(n);
        for (std::size_t i = 0; i < n; ++i) {
            v[i] = i % 13 == 5 ? std::nan("") : i % 17 == 3 ? 1e12 : g(rng);
            w[i] = 0.5 + (i % 7);
        }
        const Stats copy = summarize(v, w, default_overflow_threshold, 9);
        std::vector<double> moved = v;
        const Stats in_place = summarize(std::move(moved), w, default_overflow_threshold, 9);
        EXPECT_EQ(copy.count, in_place.count);
        EXPECT_EQ(copy.nonfinite, in_place.nonfinite);
        EXPECT_EQ(copy.overflow, in_place.overflow);
        EXPECT_EQ(copy.min, in_place.min);
        EXPECT_EQ(copy.max, in_place.max);
        EXPECT_EQ(copy.mean, in_place.mean);
        EXPECT_EQ(copy.rms, in_place.rms);
        EXPECT_EQ(copy.stddev, in_place.stddev);
        EXPECT_EQ(copy.median, in_place.median);
        EXPECT_EQ(copy.p95, in_place.p95);
        EXPECT_EQ(copy.p99, in_place.p99);
        EXPECT_EQ(copy.area_weighted_mean, in_place.area_weighted_mean);
        EXPECT_EQ(copy.histogram.edges, in_place.histogram.edges);
        EXPECT_EQ(copy.histogram.counts, in_place.histogram.counts);
    }
}

TEST(Stats, QuantileBySelectionEqualsTheSortedOne)
{
    // Few values (nth_element), and many with a heavy tail (the binned selection, one level
    // down where the bulk falls into one bin): every quantile as quantile_sorted gives it.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{101}, std::size_t{50000}}) {
        std::vector<double> v(n);
        for (double& x : v) {
            x = u(rng);
            x = x < 0.001 ? 1e9 * x : x;  // a few huge values
        }
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        for (double q : {0.0, 0.01, 0.5, 0.95, 0.99, 1.0}) {
            std::vector<double> work = v;
            EXPECT_EQ(quantile(work, q), quantile_sorted(sorted, q)) << n << " " << q;
        }
    }
}

// SPDX-License-Identifier: MIT
// One implementation of the statistics every metric reports (DESIGN §3-4), so that the same
// names mean the same numbers everywhere.
#pragma once

#include <cstddef>
#include <vector>

#include "meshdiff/export.h"

namespace meshdiff {

//! The paper's MAX: magnitudes above it are counted as overflow, not averaged (Table 1).
constexpr double default_overflow_threshold = 3.4e10;

struct Histogram
{
    std::vector<double> edges;        //!< bins + 1 increasing edges from min to max
    std::vector<std::size_t> counts;  //!< values per bin; the last bin includes max
};

//! \brief Summary of one field. Values that are not finite are counted in `nonfinite`, values
//! whose magnitude exceeds the overflow threshold in `overflow`; both are kept out of every
//! other number. With no value left, count is 0 and the numbers are 0.
struct Stats
{
    std::size_t count = 0;
    double min = 0, max = 0, mean = 0, rms = 0, stddev = 0;
    double median = 0, p95 = 0, p99 = 0;  //!< linear interpolation between order statistics
    double area_weighted_mean = 0;        //!< Σ w v / Σ w; equals mean without weights
    std::size_t overflow = 0, nonfinite = 0;
    Histogram histogram;
};

//! \brief Summarises `values`.
//! \param weights empty, or one non-negative weight per value (vertex areas A/3).
//! \param bins histogram bins, >= 1.
//! \throw InvalidInputError when weights has the wrong size or bins < 1.
MESHDIFF_CORE_API Stats summarize(const std::vector<double>& values,
                                  const std::vector<double>& weights = {},
                                  double overflow_threshold = default_overflow_threshold,
                                  int bins = 64);
//! \brief summarize() that takes the values over as its working storage instead of copying
//! them (the same Stats; the values are consumed): for fields nobody reads afterwards.
MESHDIFF_CORE_API Stats summarize(std::vector<double>&& values,
                                  const std::vector<double>& weights = {},
                                  double overflow_threshold = default_overflow_threshold,
                                  int bins = 64);

//! \return the q-quantile (q in [0,1]) of sorted finite values, linear between order statistics
//! (the "type 7" rule of R and numpy). \pre sorted is non-empty and ascending.
MESHDIFF_CORE_API double quantile_sorted(const std::vector<double>& sorted, double q);

//! \return the same q-quantile of unsorted finite values, found by selection (about two passes
//! over them, as summarize() finds its median and percentiles) instead of a sort; `values` is
//! reordered. \pre values is non-empty and finite, q in [0,1].
MESHDIFF_CORE_API double quantile(std::vector<double>& values, double q);

}  // namespace meshdiff

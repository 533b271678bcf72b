// SPDX-License-Identifier: MIT
// Helpers for metric tests: find a field or scalar of a MetricResult, and error summaries of a
// per-vertex field against an analytic truth.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/metric.h"

namespace meshdiff::test {

//! The field with this report key, or nullptr.
inline const MetricField* field_of(const MetricResult& r, const std::string& report_key)
{
    for (const auto& f : r.fields) {
        if (f.report_key == report_key) {
            return &f;
        }
    }
    return nullptr;
}

//! The scalar at this dotted path; a test failure (and -1) when there is none.
inline double scalar_of(const MetricResult& r, const std::string& path)
{
    for (const auto& [k, x] : r.scalars) {
        if (k == path) {
            return x;
        }
    }
    ADD_FAILURE() << "no scalar " << path;
    return -1;
}

struct ErrorSummary
{
    double rms = 0, max = 0;
};

//! RMS and max of |values[v] − truth(position of v)| over every vertex of `m`.
inline ErrorSummary error_against(const TriangleMesh& m, const std::vector<double>& values,
                                  const std::function<double(const Vec3&)>& truth)
{
    ErrorSummary e;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
        const double d = std::abs(values[v] - truth(m.positions[v]));
        e.rms += d * d;
        e.max = std::max(e.max, d);
    }
    e.rms = std::sqrt(e.rms / static_cast<double>(m.n_vertices()));
    return e;
}

}  // namespace meshdiff::test

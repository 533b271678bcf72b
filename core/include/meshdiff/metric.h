// SPDX-License-Identifier: MIT
// The Metric interface: per-vertex fields plus scalars, computed between BASE and OTHER.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "meshdiff/comparison.h"
#include "meshdiff/export.h"
#include "meshdiff/field.h"
#include "meshdiff/metric_contributions.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! \brief One per-vertex field of BASE that a metric produced, and where it goes in the report.
struct MetricField
{
    ScalarField field;  //!< field.name is the CSV / fields-PLY column ("gaussian_curvature_base")
    //! The key under the metric's report object where its Stats go ("field", "signed", "base",
    //! "other", "difference"; DESIGN §4).
    std::string report_key;
};

//! \brief What a metric returns. Core derives the Stats of each field (one implementation) and
//! builds the report object of the metric from `fields` and `scalars`.
struct MetricResult
{
    std::vector<MetricField> fields;
    //! Numbers placed in the report by dotted path: {"normals_opposite", 3},
    //! {"base_to_other.lower", 0.1}, {"area.change_pct", -0.5}.
    std::vector<std::pair<std::string, double>> scalars;
    std::vector<std::string> warnings;  //!< non-fatal; plugins never print
};

//! \brief A comparison metric. Stateless and const, so the host may call it from any thread.
//! Fields are per BASE vertex or, with location Face, per BASE face; a value the metric cannot
//! define (zero-area neighbourhood, ...) is +inf or NaN and is counted by the Stats, never
//! averaged.
class MESHDIFF_CORE_API Metric
{
public:
    virtual ~Metric();
    //! \throw InvalidInputError, ParamError, Cancelled
    virtual MetricResult compute(const Comparison& comparison, const ParamSet& params,
                                 Progress& progress) const = 0;
    //! What the metric contributes to summaries, tables and the GUI, and how to schedule it,
    //! for these parameters (a mode parameter may change it). The default declares nothing:
    //! the metric's numbers still reach the report and the CSV.
    //! \throw ParamError
    virtual MetricContributions contributions(const ParamSet& params) const;
};

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// The GUI's numbers panel as plain data (tested without a window): what each metric of a
// report declared for the GUI (MetricContributions::gui), formatted.
#pragma once

#include <string>
#include <vector>

#include "meshdiff/engine/report.h"

namespace meshdiff::gui {

struct NumberRow
{
    std::string metric;  //!< the metric's report key ("distance")
    std::string label;   //!< "distance mean"
    std::string value;   //!< formatted, "–" when the report has none
    std::string unit;
    Better better = Better::Lower;
    //! A length's share of BASE's bounding-box diagonal ("1.63% of diag"); empty otherwise.
    std::string percent_of_diagonal;
};

//! \brief One row per declared GUI number of every metric of the forward report, in report
//! order. A metric that declared none shows the mean and maximum of each of its Stats and each
//! scalar, so that a new metric is visible without declaring anything.
std::vector<NumberRow> numbers_model(const engine::Report& report);

}  // namespace meshdiff::gui

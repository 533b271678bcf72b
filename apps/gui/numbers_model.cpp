// SPDX-License-Identifier: MIT
#include "numbers_model.h"

#include <cmath>
#include <optional>

#include "meshdiff/engine/summary.h"

namespace meshdiff::gui {

std::vector<NumberRow> numbers_model(const engine::Report& report)
{
    std::vector<NumberRow> rows;
    for (const engine::MetricReport& m : report.metrics) {
        std::vector<MetricColumn> columns = m.declared.gui;
        if (columns.empty()) {
            for (const auto& [key, stats] : m.stats) {
                columns.push_back({key + ".mean", key + " mean", "", Better::Lower});
                columns.push_back({key + ".max", key + " max", "", Better::Lower});
            }
            for (const auto& [path, value] : m.scalars) {
                columns.push_back({path, path, "", Better::Neither});
            }
        }
        // A length also as a percentage of BASE's bounding-box diagonal, as the console shows.
        const double diagonal = report.base.box.diagonal();
        for (const MetricColumn& c : columns) {
            const std::optional<double> v = m.value(c.path);
            std::string text = engine::format_value(v, "%.6g");
            std::string percent;
            if (v && c.unit == "length") {
                percent = engine::percent_of_diagonal(*v, diagonal);
                percent += percent.empty() ? "" : " of diag";
            }
            rows.push_back({m.key, c.label, text, c.unit, c.better, percent});
        }
    }
    return rows;
}

}  // namespace meshdiff::gui

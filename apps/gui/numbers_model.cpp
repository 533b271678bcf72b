// SPDX-License-Identifier: MIT
#include "numbers_model.h"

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
        for (const MetricColumn& c : columns) {
            rows.push_back(
                {m.key, c.label, engine::format_value(m.value(c.path), "%.6g"), c.unit, c.better});
        }
    }
    return rows;
}

}  // namespace meshdiff::gui

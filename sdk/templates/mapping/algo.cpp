#include "template_name.h"

#include <algorithm>
#include <cmath>

namespace template_name {

meshdiff::MappingOutput map(const std::vector<double>& values, double threshold,
                            double overflow_threshold)
{
    meshdiff::MappingOutput out;
    out.colors.reserve(values.size());
    std::size_t nan = 0, over = 0;
    double lo = threshold, hi = threshold;
    for (double v : values) {
        if (!std::isfinite(v)) {
            ++nan;
            out.colors.push_back(undefined);
        } else if (std::abs(v) > overflow_threshold) {
            ++over;
            out.colors.push_back(overflow);
        } else {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            out.colors.push_back(v <= threshold ? below : above);
        }
    }
    out.range = {lo, hi};
    out.ramp = {below, above};
    if (nan) {
        out.legend.push_back({undefined, "not finite: " + std::to_string(nan) + " vertices"});
    }
    if (over) {
        out.legend.push_back({overflow, "overflow: " + std::to_string(over) + " vertices"});
    }
    return out;
}

}  // namespace template_name

// SPDX-License-Identifier: MIT
#include "meshdiff/engine/memory_estimate.h"

#include <algorithm>
#include <cstdio>

#include "meshdiff/limits.h"

namespace meshdiff::engine {

namespace {

double declared(const ComponentInfo& info)
{
    return info.bytes_per_face > 0 ? info.bytes_per_face : undeclared_bytes_per_face;
}

}  // namespace

std::string format_count(double count)
{
    char text[32];
    if (count >= 1e9) {
        std::snprintf(text, sizeof text, "%.3gG", count / 1e9);
    } else if (count >= 1e6) {
        std::snprintf(text, sizeof text, "%.3gM", count / 1e6);
    } else if (count >= 1e4) {
        std::snprintf(text, sizeof text, "%.3gk", count / 1e3);
    } else {
        std::snprintf(text, sizeof text, "%.0f", count);
    }
    return text;
}

MemoryEstimate estimate_compare(Registry& registry, const MeshCounts& base, const MeshCounts& other,
                                const std::vector<std::string>& metric_ids, bool both_directions,
                                bool keep_fields)
{
    double working = 0;
    for (const std::string& id : metric_ids) {
        working = std::max(working, declared(registry.find(ComponentKind::Metric, id)));
    }
    const double fb = base.faces, fo = other.faces;
    const double forward = other_bytes_per_face * fo + working * fb;
    const double reverse = reverse_bytes_per_face * fb + working * fo;
    double bytes = process_bytes + base_bytes_per_face * (fb + fo) +
                   (both_directions ? std::max(forward, reverse) : forward);
    if (keep_fields) {
        bytes += kept_field_bytes_per_face * fb;
    }
    return {.bytes = bytes,
            .what = "compare of " + format_count(fb) + " against " + format_count(fo) +
                    " triangles" + (both_directions ? ", both directions" : ""),
            .exact = base.exact && other.exact};
}

MemoryEstimate estimate_simplify(Registry& registry, const MeshCounts& input,
                                 std::string_view method_id)
{
    const ComponentInfo& info = registry.find(ComponentKind::Simplifier, method_id);
    return {.bytes = process_bytes + (mesh_bytes_per_face + declared(info)) * input.faces,
            .what = std::string(info.short_name()) + " simplification of " +
                    format_count(input.faces) + " triangles",
            .exact = input.exact};
}

void check_memory(const MemoryEstimate& e)
{
    check_memory_estimate(e.bytes, e.what + (e.exact ? "" : " (counted from the file sizes)"));
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// Version numbers of the tool and of the plugin interface.
#pragma once

#include <string_view>

#define MESHDIFF_VERSION_STRING "0.1.0"

//! Bump on ANY change to a core interface header (mesh.h, params.h, component.h, the four kind
//! headers, plugin.h, registry.h, and the types they pass: closest_point.h's ClosestPoint): a
//! plugin built against another value is refused at load time. 2: ClosestPoint without its point.
//! 3: ReadInput::threads. 4: Metric::contributions. 5: comparison pairs passed as
//! std::span<const ClosestPoint> (no allocator in the ABI); MeshAdjacency. 6: the SDK:
//! Simplifier::target_support, Registrar::add<T>, Registry folders with their sources,
//! MetricContributions::run_by_default. 7: the memory estimate: Reader::counts (MeshCounts),
//! ComponentInfo::bytes_per_face; Writer::write_to (streamed output). 8: Reader::check_head
//! (a `.gz` file's head checked before the rest is inflated).
#define MESHDIFF_API_VERSION 8u

namespace meshdiff {
//! \return the tool version, "X.Y.Z", written into every report.
inline constexpr std::string_view version()
{
    return MESHDIFF_VERSION_STRING;
}
}  // namespace meshdiff

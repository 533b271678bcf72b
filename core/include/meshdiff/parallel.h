// SPDX-License-Identifier: MIT
// Parallel loops on TBB with an explicit thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

#include "meshdiff/export.h"
#include "meshdiff/progress.h"

namespace meshdiff {

//! \brief Calls body(begin, end) over disjoint ranges covering [0, n), on up to `threads`
//! threads (0 = all cores). Each index is visited exactly once; results written per index are
//! therefore identical at any thread count. Exceptions from `body` propagate to the caller.
MESHDIFF_CORE_API void parallel_for(std::size_t n, int threads,
                                    const std::function<void(std::size_t, std::size_t)>& body,
                                    std::size_t grain = 256);

//! \brief parallel_for over [0, n) in chunks of `chunk` indices: body(begin, end) once per chunk.
//! After each chunk the share of chunks done is reported to `progress` under `stage`, from the
//! worker (so a caller that stops at the first report saves most of the work, at any thread
//! count); once cancellation is requested no further chunk starts. The caller's own final
//! progress.check() throws Cancelled.
MESHDIFF_CORE_API void parallel_chunks(std::size_t n, std::size_t chunk, int threads,
                                       Progress& progress, std::string_view stage,
                                       const std::function<void(std::size_t, std::size_t)>& body);

//! Number of threads a `threads` argument of 0 means on this machine.
MESHDIFF_CORE_API int hardware_threads();

}  // namespace meshdiff

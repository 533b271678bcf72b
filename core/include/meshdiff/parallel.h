// SPDX-License-Identifier: MIT
// Parallel loops on TBB with an explicit thread count.
#pragma once

#include <cstddef>
#include <functional>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Calls body(begin, end) over disjoint ranges covering [0, n), on up to `threads`
//! threads (0 = all cores). Each index is visited exactly once; results written per index are
//! therefore identical at any thread count. Exceptions from `body` propagate to the caller.
MESHDIFF_CORE_API void parallel_for(std::size_t n, int threads,
                                    const std::function<void(std::size_t, std::size_t)>& body,
                                    std::size_t grain = 256);

//! Number of threads a `threads` argument of 0 means on this machine.
MESHDIFF_CORE_API int hardware_threads();

}  // namespace meshdiff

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

//! \brief Allocates `bytes` from the heap, writes one byte per page on up to `threads` threads
//! and frees them again, so that the allocations that follow find pages the OS (and the host,
//! on a VM) already backs instead of faulting them in on the allocating thread.
//!
//! Why: on this project's VMs the first touch of memory freed earlier by any process costs
//! ~2 ms/MB on one thread and ~1 ms/MB on two, and a std::vector is first touched (resize,
//! push_back) on the one thread that fills it. Only useful when malloc keeps freed memory in
//! the heap (glibc with glibc.malloc.mmap_max=0 and a high trim threshold, as the meshdiff
//! executable sets): otherwise the block is unmapped at free and the touch is wasted. Does
//! nothing for threads == 1 (the same work either way) or when the allocation fails.
MESHDIFF_CORE_API void prefault_heap(std::size_t bytes, int threads);

//! Number of threads a `threads` argument of 0 means on this machine.
MESHDIFF_CORE_API int hardware_threads();

}  // namespace meshdiff

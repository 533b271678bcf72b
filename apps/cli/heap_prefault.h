// SPDX-License-Identifier: MIT
// A tuning of the meshdiff executable for this project's VMs, kept out of the libraries: the
// engine and the plugins never see it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace meshdiff::cli {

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
void prefault_heap(std::size_t bytes, int threads);

//! The heap a compare of these input files touches, prefaulted when the executable's malloc
//! settings (cli.h's malloc_tunables) are in force; nothing otherwise. The meshes, pairs and
//! fields of a run take about 2-3 times the input files' bytes (the 28 MB 1M/100k PLY pair: 71
//! MB of heap at the peak of a distance run, measured with heaptrack), most of it filled on one
//! thread. At most half of max_memory() (limits.h): it runs before the memory estimate.
void prefault_for_inputs(const std::vector<std::string>& paths, int threads);

}  // namespace meshdiff::cli

// SPDX-License-Identifier: MIT
// The `meshdiff` command line as a library, so tests can drive it without a process.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace meshdiff::cli {

//! The glibc malloc settings the executable restarts itself with (main.cpp): transparent huge
//! pages, no block with a mapping of its own, the heap top never given back. With the last two,
//! freed memory stays in the process, which compare's heap prefault relies on.
inline constexpr const char* malloc_tunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=4294967296";

//! Exit statuses of DESIGN §2.
enum ExitCode : int { Success = 0, Failure = 1, Usage = 2 };

//! \brief Runs one command line (without the program name).
//! Errors go to `err` as one line "meshdiff: error: ..." and give Failure; bad usage prints the
//! usage and gives Usage. Never throws.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace meshdiff::cli

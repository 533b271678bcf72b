// SPDX-License-Identifier: MIT
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "cli.h"
#include "meshdiff/output_files.h"

namespace {

//! \brief Restarts the process once with glibc's malloc asked to back its memory with
//! transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, glibc >= 2.35).
//!
//! A comparison touches a few hundred MB once (file bytes, positions, indices, pairs). With
//! 4 KiB pages that is ~40k page faults on a 1M-face pair, measured at 28% of the CPU time of an
//! exact-distance run on a VM; with THP in the kernel's default `madvise` mode, only malloc can
//! ask for huge pages, and it reads the tunable at start-up only. Skipped when the tunable is
//! already set (by us or by the user) or MESHDIFF_NO_HUGEPAGES is set; a failed exec simply
//! continues.
//!
//! The same restart keeps freed memory in the process (glibc.malloc.mmap_max=0: no block gets
//! its own mapping, which free() would unmap at once; glibc.malloc.trim_threshold=4 GiB: the
//! heap top is not given back). The metrics of one run allocate and free fields, normals and
//! neighbourhoods of similar sizes one after another; reusing those pages instead of faulting
//! fresh ones in took the system time of a full 1M-face compare from 0.3-0.6 s to under 0.2 s.
//! Large blocks of threads other than the main one still get memory: glibc retries them in the
//! main arena.
void reexec_with_huge_pages(char** argv)
{
    const char* env = std::getenv("GLIBC_TUNABLES");
    const bool had = env != nullptr;
    const std::string old = had ? env : "";
    if (std::getenv("MESHDIFF_NO_HUGEPAGES") ||
        old.find("glibc.malloc.hugetlb") != std::string::npos) {
        return;
    }
    const std::string ours = meshdiff::cli::malloc_tunables;
    const std::string value = old.empty() ? ours : old + ":" + ours;
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) {
        return;
    }
    execv("/proc/self/exe", argv);
    // The exec failed: run as we are, with the environment as it was.
    if (had) {
        setenv("GLIBC_TUNABLES", old.c_str(), 1);
    } else {
        unsetenv("GLIBC_TUNABLES");
    }
}

}  // namespace

int main(int argc, char** argv)
{
    reexec_with_huge_pages(argv);
    // Ctrl-C or a kill during a write removes the temporary files instead of leaving a
    // NAME.tmpXXXXXX of hundreds of MB.
    meshdiff::remove_temporary_outputs_on_signals();
    std::ios::sync_with_stdio(false);
    return meshdiff::cli::run(std::vector<std::string>(argv + 1, argv + argc), std::cout,
                              std::cerr);
}

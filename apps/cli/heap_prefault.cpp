// SPDX-License-Identifier: MIT
#include "heap_prefault.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "meshdiff/limits.h"
#include "meshdiff/parallel.h"
#include "cli.h"

namespace meshdiff::cli {

void prefault_heap(std::size_t bytes, int threads)
{
    const int t = threads > 0 ? threads : hardware_threads();
    const long page = ::sysconf(_SC_PAGESIZE);
    if (t == 1 || bytes == 0 || page <= 0) {
        return;
    }
    auto* p = static_cast<volatile char*>(std::malloc(bytes));
    if (p == nullptr) {
        return;
    }
    const auto step = static_cast<std::size_t>(page);
    parallel_for((bytes + step - 1) / step, t,
                 [&](std::size_t b, std::size_t e) {
                     for (std::size_t i = b; i < e; ++i) {
                         p[i * step] = 0;
                     }
                 },
                 256);
    std::free(const_cast<char*>(p));
}

void prefault_for_inputs(const std::vector<std::string>& paths, int threads)
{
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables == nullptr ||
        std::string_view(tunables).find(malloc_tunables) == std::string_view::npos) {
        return;
    }
    std::uintmax_t bytes = 0;
    for (const std::string& path : paths) {
        std::error_code ec;
        const std::uintmax_t size = std::filesystem::file_size(path, ec);
        bytes += ec ? 0 : size;
    }
    // It runs before the memory estimate refuses a run that cannot fit: at most half the run's
    // limit, so a refused run never touches more than that.
    prefault_heap(static_cast<std::size_t>(
                      std::min<std::uintmax_t>({2 * bytes, 1ull << 32, max_memory() / 2})),
                  threads);
}

}  // namespace meshdiff::cli

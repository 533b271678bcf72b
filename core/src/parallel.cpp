// SPDX-License-Identifier: MIT
#include "meshdiff/parallel.h"

#include <algorithm>
#include <atomic>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "meshdiff/limits.h"

namespace meshdiff {

int hardware_threads()
{
    return tbb::info::default_concurrency();
}

void parallel_for(std::size_t n, int threads,
                  const std::function<void(std::size_t, std::size_t)>& body, std::size_t grain)
{
    if (n == 0) {
        return;
    }
    // A count past the limit is refused (TBB's allocator crashed at 100000); a count past the
    // cores runs on the cores, since results are the same at any count and TBB would otherwise
    // print a two-line warning that it ignores the extra workers.
    const int t = std::min(checked_threads(threads, "threads") > 0 ? threads : hardware_threads(),
                           hardware_threads());
    if (t == 1 || n <= grain) {
        body(0, n);
        return;
    }
    tbb::task_arena arena(t);
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, n, grain),
            [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
}

void parallel_chunks(std::size_t n, std::size_t chunk, int threads, Progress& progress,
                     std::string_view stage,
                     const std::function<void(std::size_t, std::size_t)>& body)
{
    const std::size_t chunks = (n + chunk - 1) / chunk;
    std::atomic<std::size_t> done{0};
    parallel_for(
        chunks, threads,
        [&](std::size_t cb, std::size_t ce) {
            for (std::size_t c = cb; c < ce; ++c) {
                if (progress.cancelled()) {
                    return;
                }
                body(c * chunk, std::min(n, (c + 1) * chunk));
                progress.report(static_cast<double>(++done) / static_cast<double>(chunks), stage);
            }
        },
        1);
}

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
#include "meshdiff/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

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
    const int t = threads > 0 ? threads : hardware_threads();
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

}  // namespace meshdiff

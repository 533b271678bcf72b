// SPDX-License-Identifier: MIT
#include "meshdiff/parallel.h"

#include <atomic>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

using namespace meshdiff;

TEST(ParallelFor, VisitsEveryIndexOnceAtAnyThreadCount)
{
    for (int threads : {1, 2, 3, 0}) {
        std::vector<std::atomic<int>> seen(100003);
        parallel_for(seen.size(), threads, [&](std::size_t b, std::size_t e) {
            for (std::size_t i = b; i < e; ++i) {
                ++seen[i];
            }
        });
        for (std::size_t i = 0; i < seen.size(); ++i) {
            ASSERT_EQ(seen[i].load(), 1) << "index " << i << ", " << threads << " threads";
        }
    }
}

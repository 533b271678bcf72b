// SPDX-License-Identifier: MIT
#include "heap_prefault.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

using namespace meshdiff::cli;

TEST(PrefaultHeap, AnySizeIsSafeAndLeavesTheHeapUsable)
{
    // Sizes that are not a whole number of pages, and nothing, on one and two threads. (A
    // failing allocation returns at once; sanitizers abort on one, so it is not tried here.)
    for (int threads : {1, 2}) {
        for (std::size_t bytes :
             {std::size_t{0}, std::size_t{1}, std::size_t{4097}, std::size_t{3} << 20}) {
            prefault_heap(bytes, threads);
        }
        std::vector<std::uint8_t> after(std::size_t{3} << 20, 7);
        EXPECT_EQ(after.back(), 7);
    }
}

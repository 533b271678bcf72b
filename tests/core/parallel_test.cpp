// SPDX-License-Identifier: MIT
#include "meshdiff/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"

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

TEST(ParallelChunks, EachIndexOnceAndEveryChunkReported)
{
    for (const int threads : {1, 2}) {
        std::vector<int> seen(10000, 0);
        std::vector<double> reports;
        std::mutex m;
        meshdiff::Progress p([&](double f, std::string_view stage) {
            EXPECT_EQ(stage, "stage");
            const std::lock_guard lock(m);
            reports.push_back(f);
            return true;
        });
        meshdiff::parallel_chunks(seen.size(), 1000, threads, p, "stage",
                                  [&](std::size_t b, std::size_t e) {
                                      EXPECT_LE(e - b, 1000u);
                                      for (std::size_t i = b; i < e; ++i) ++seen[i];
                                  });
        EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 10000);
        ASSERT_EQ(reports.size(), 10u);
        std::sort(reports.begin(), reports.end());
        for (std::size_t i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(reports[i], (i + 1) / 10.0);
    }
}

TEST(ParallelChunks, StoppingAtTheFirstReportSavesTheRest)
{
    std::size_t chunks = 0;
    meshdiff::Progress p([](double, std::string_view) { return false; });
    meshdiff::parallel_chunks(100000, 100, 1, p, "stage",
                              [&](std::size_t, std::size_t) { ++chunks; });
    EXPECT_EQ(chunks, 1u);
    EXPECT_TRUE(p.cancelled());
    EXPECT_THROW(p.check(1.0, "stage"), meshdiff::Cancelled);
}

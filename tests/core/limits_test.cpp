// SPDX-License-Identifier: MIT
#include "meshdiff/limits.h"

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/mesh_io.h"
#include "meshdiff/parallel.h"

using namespace meshdiff;

TEST(Limits, ThreadsAreBoundedByAMultipleOfTheCores)
{
    EXPECT_EQ(max_threads(), std::min(1024, 64 * hardware_threads()));
    EXPECT_EQ(checked_threads(0), 0);
    EXPECT_EQ(checked_threads(max_threads()), max_threads());
    EXPECT_THROW(checked_threads(max_threads() + 1), ParamError);
    EXPECT_THROW(checked_threads(-1), ParamError);
    // parallel_for crashed inside TBB's allocator at 100000 threads.
    EXPECT_THROW(parallel_for(1000, 100000, [](std::size_t, std::size_t) {}), ParamError);
    int calls = 0;
    parallel_for(10, max_threads(), [&](std::size_t b, std::size_t e) { calls += int(e - b); });
    EXPECT_EQ(calls, 10);
}

TEST(Limits, DecompressionIsBoundedAbsolutely)
{
    const std::string zeros(8 << 20, '\0');
    const std::string z = gzip(zeros);
    set_max_input_bytes(1 << 20);
    try {
        gunzip(z, "bomb.off.gz");
        ADD_FAILURE() << "inflated past the limit";
    } catch (const IOError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bomb.off.gz"), std::string::npos) << what;
        EXPECT_NE(what.find("--max-input-bytes"), std::string::npos) << what;
    }
    set_max_input_bytes(0);
    EXPECT_EQ(gunzip(z, "ok.gz").size(), zeros.size());
    EXPECT_GE(max_input_bytes(), std::uint64_t{256} << 20);
}

TEST(Limits, MemoryEstimatesBeyondTheMachineAreRefused)
{
    EXPECT_NO_THROW(check_memory_estimate(1e6, "gen:cube"));
    try {
        check_memory_estimate(1e18, "gen:torus");
        ADD_FAILURE();
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("gen:torus: needs about 1000 PB"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(format_bytes(9.4e9), "9.4 GB");
}

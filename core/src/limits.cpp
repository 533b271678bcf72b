// SPDX-License-Identifier: MIT
#include "meshdiff/limits.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"

namespace meshdiff {

namespace {

std::atomic<std::uint64_t> input_limit{0};   // 0: the default from the available memory
std::atomic<std::uint64_t> memory_limit{0};  // 0: the available memory

}  // namespace

int max_threads()
{
    return std::min(1024, 64 * std::max(1, hardware_threads()));
}

int checked_threads(int threads, std::string_view option)
{
    if (threads < 0) {
        throw ParamError(std::string(option) + " " + std::to_string(threads) + " must be >= 0");
    }
    if (threads > max_threads()) {
        throw ParamError(std::string(option) + " " + std::to_string(threads) +
                         " is above the limit of " + std::to_string(max_threads()) +
                         " (64 per core on " + std::to_string(hardware_threads()) +
                         " cores, at most 1024)");
    }
    return threads;
}

std::uint64_t available_memory()
{
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kb = 0;
    std::string unit;
    while (in >> key >> kb >> unit) {
        if (key == "MemAvailable:") {
            return kb * 1024;
        }
    }
    return 0;
}

std::uint64_t max_memory()
{
    if (const std::uint64_t set = memory_limit.load()) {
        return set;
    }
    const std::uint64_t avail = available_memory();
    return avail == 0 ? std::uint64_t{64} << 30 : avail;
}

void set_max_memory(std::uint64_t bytes)
{
    memory_limit.store(bytes);
}

bool max_memory_is_set()
{
    return memory_limit.load() != 0;
}

std::uint64_t max_input_bytes()
{
    if (const std::uint64_t set = input_limit.load()) {
        return set;
    }
    constexpr std::uint64_t floor = std::uint64_t{256} << 20;
    return std::max(floor, max_memory() / 2);
}

void set_max_input_bytes(std::uint64_t bytes)
{
    input_limit.store(bytes);
}

std::string format_bytes(double bytes)
{
    const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000 && u < 5) {
        bytes /= 1000;
        ++u;
    }
    char text[32];
    std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.4g %s", bytes, units[u]);
    return text;
}

std::string memory_limit_text()
{
    if (max_memory_is_set()) {
        return "the limit of " + format_bytes(double(max_memory())) + " (--max-memory)";
    }
    return available_memory() ? "the " + format_bytes(double(max_memory())) + " available"
                              : "the " + format_bytes(double(max_memory())) + " allowed";
}

void check_memory_estimate(double bytes, std::string_view what)
{
    if (bytes > double(max_memory())) {
        throw InvalidInputError(std::string(what) + ": needs about " + format_bytes(bytes) +
                                " of memory, above " + memory_limit_text() +
                                (max_memory_is_set() ? "" : " (--max-memory sets the limit where "
                                                            "swap or a larger node allows more)"));
    }
}

}  // namespace meshdiff

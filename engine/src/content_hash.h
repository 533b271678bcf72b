// SPDX-License-Identifier: MIT
// Internal to the engine: the study's content hash (cache keys, the Slurm plan's identity).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace meshdiff::engine {

//! FNV-1a, 64 bit: a content hash for cache keys (not a security boundary).
struct Hasher
{
    std::uint64_t h = 1469598103934665603ull;
    void bytes(const void* data, std::size_t n)
    {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    }
    void text(const std::string& s)
    {
        const std::uint64_t n = s.size();
        bytes(&n, sizeof n);
        bytes(s.data(), s.size());
    }
    std::string hex() const
    {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

}  // namespace meshdiff::engine

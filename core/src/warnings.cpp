// SPDX-License-Identifier: MIT
#include "meshdiff/warnings.h"

#include <cstdio>
#include <mutex>

#include "meshdiff/output_files.h"

namespace meshdiff {

namespace {

std::mutex warning_mutex;
std::function<void(const std::string&)> warning_handler;  // empty: stderr

}  // namespace

void warn(const std::string& message)
{
    const std::string line = escape_control(message);
    std::lock_guard lock(warning_mutex);
    if (warning_handler) {
        warning_handler(line);
    } else {
        std::fprintf(stderr, "meshdiff: warning: %s\n", line.c_str());
    }
}

std::function<void(const std::string&)> set_warning_handler(
    std::function<void(const std::string&)> handler)
{
    std::lock_guard lock(warning_mutex);
    std::swap(warning_handler, handler);
    return handler;
}

}  // namespace meshdiff

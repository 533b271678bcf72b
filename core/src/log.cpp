// SPDX-License-Identifier: MIT
#include "meshdiff/log.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <mutex>

#include "meshdiff/errors.h"
#include "meshdiff/output_files.h"

namespace meshdiff {

namespace {

std::mutex log_mutex;
LogHandler log_handler;
// Read without the lock by log_enabled, so a disabled Debug line costs one load.
std::atomic<int> log_level{static_cast<int>(LogLevel::Off)};

constexpr std::pair<LogLevel, std::string_view> names[] = {
    {LogLevel::Trace, "trace"}, {LogLevel::Debug, "debug"}, {LogLevel::Info, "info"},
    {LogLevel::Warn, "warn"},   {LogLevel::Error, "error"}, {LogLevel::Off, "off"}};

}  // namespace

LogLevel parse_log_level(std::string_view text)
{
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "warning") {
        return LogLevel::Warn;
    }
    for (const auto& [level, name] : names) {
        if (lower == name) {
            return level;
        }
    }
    throw ParamError("log level '" + escape_control(text) +
                     "': expected trace, debug, info, warn, error or off");
}

std::string_view to_string(LogLevel level)
{
    for (const auto& [l, name] : names) {
        if (l == level) {
            return name;
        }
    }
    return "off";
}

bool log_enabled(LogLevel level)
{
    return level != LogLevel::Off &&
           static_cast<int>(level) >= log_level.load(std::memory_order_relaxed);
}

void log_message(LogLevel level, std::string_view message)
{
    if (!log_enabled(level)) {
        return;
    }
    const std::string line = escape_control(message);
    std::lock_guard lock(log_mutex);
    if (log_handler) {
        log_handler(level, line);
    }
}

std::pair<LogHandler, LogLevel> set_log_handler(LogHandler handler, LogLevel min_level)
{
    std::lock_guard lock(log_mutex);
    std::pair<LogHandler, LogLevel> previous{std::move(log_handler),
                                             static_cast<LogLevel>(log_level.load())};
    log_handler = std::move(handler);
    log_level.store(static_cast<int>(log_handler ? min_level : LogLevel::Off));
    return previous;
}

}  // namespace meshdiff

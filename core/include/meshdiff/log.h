// SPDX-License-Identifier: MIT
// The log: what core, the engine and plugins have to say beyond results and warnings (plugin
// loading at Debug, timings at Info). Nothing here prints: the front end's handler decides where
// a message goes (the CLI and the GUI send it to spdlog), so plugins never print themselves.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "meshdiff/export.h"

namespace meshdiff {

enum class LogLevel : int { Trace, Debug, Info, Warn, Error, Off };

//! "trace", "debug", "info", "warn" (or "warning"), "error" or "off", in any case.
//! \throw ParamError naming the choices.
MESHDIFF_CORE_API LogLevel parse_log_level(std::string_view text);
MESHDIFF_CORE_API std::string_view to_string(LogLevel level);

//! Whether a message at `level` reaches a handler: build costly messages only then.
MESHDIFF_CORE_API bool log_enabled(LogLevel level);

//! Hands one line to the handler when `level` is at or above its level; any thread. Control
//! characters are escaped, so a file name cannot forge a second line.
MESHDIFF_CORE_API void log_message(LogLevel level, std::string_view message);

using LogHandler = std::function<void(LogLevel, const std::string&)>;

//! Sets the handler and the lowest level it is given (an empty handler: no log, the default).
//! \return the previous handler and level, for the caller to restore.
MESHDIFF_CORE_API std::pair<LogHandler, LogLevel> set_log_handler(LogHandler handler,
                                                                  LogLevel min_level);

}  // namespace meshdiff

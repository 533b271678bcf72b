// SPDX-License-Identifier: MIT
// The apps' log: spdlog, fed by core's log_message() and warn(), for one CLI command or one GUI
// session. spdlog stays out of this header (it costs seconds per file that includes it).
#pragma once

#include <cstddef>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "meshdiff/log.h"

namespace meshdiff::app {

struct AppLogOptions
{
    //! --log-level; empty: the MESHDIFF_LOG variable, else warn (the warnings only).
    std::string level;
    bool verbose = false;  //!< -v: debug, unless a level is given
    bool quiet = false;    //!< --quiet: only errors reach the stream (the file keeps its level)
    //! --log-file: appended, one timestamped line per message, at the level but at least info.
    std::string file;
    //! Lines kept for a GUI panel (0: none).
    std::size_t keep_lines = 0;
    //! The program named at the start of each line on the stream.
    std::string name = "meshdiff";
};

//! The level a set of options asks for (level, else -v, else MESHDIFF_LOG, else warn).
//! \throw ParamError for a bad name (from the option or the variable).
LogLevel requested_level(const AppLogOptions& o);

//! \brief While it lives: messages go to `stream` as "NAME: LEVEL: message" ("meshdiff:
//! warning: ..." as before for warnings) and to the log file; core's log and warning handlers
//! point here. The destructor restores the previous handlers.
//! \throw ParamError (a bad level), IOError (a log file that cannot be opened)
class AppLog
{
public:
    AppLog(const AppLogOptions& options, std::ostream& stream);
    ~AppLog();
    AppLog(const AppLog&) = delete;
    AppLog& operator=(const AppLog&) = delete;

    LogLevel level() const;
    //! The last `keep_lines` lines, oldest first, as "LEVEL: message".
    std::vector<std::string> recent() const;
    //! One line to the log file only (the CLI's final error, which it prints itself).
    void to_file(LogLevel level, const std::string& line);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace meshdiff::app

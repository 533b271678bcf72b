// SPDX-License-Identifier: MIT
#include "app_log.h"

#include <cstdlib>
#include <functional>
#include <mutex>

#include <spdlog/logger.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/sinks/ringbuffer_sink.h>

#include "meshdiff/errors.h"
#include "meshdiff/output_files.h"
#include "meshdiff/warnings.h"

namespace meshdiff::app {

namespace {

spdlog::level::level_enum to_spdlog(LogLevel l)
{
    switch (l) {
        case LogLevel::Trace:
            return spdlog::level::trace;
        case LogLevel::Debug:
            return spdlog::level::debug;
        case LogLevel::Info:
            return spdlog::level::info;
        case LogLevel::Warn:
            return spdlog::level::warn;
        case LogLevel::Error:
            return spdlog::level::err;
        case LogLevel::Off:
            break;
    }
    return spdlog::level::off;
}

}  // namespace

LogLevel requested_level(const AppLogOptions& o)
{
    if (!o.level.empty()) {
        return parse_log_level(o.level);
    }
    if (o.verbose) {
        return LogLevel::Debug;
    }
    if (const char* env = std::getenv("MESHDIFF_LOG"); env && *env) {
        try {
            return parse_log_level(env);
        } catch (const ParamError& e) {
            throw ParamError(std::string("MESHDIFF_LOG: ") + e.what());
        }
    }
    return LogLevel::Warn;
}

struct AppLog::Impl
{
    LogLevel level = LogLevel::Warn;
    std::shared_ptr<spdlog::logger> logger;
    std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> ring;
    std::shared_ptr<spdlog::sinks::basic_file_sink_mt> file;
    std::pair<LogHandler, LogLevel> previous_log;
    std::function<void(const std::string&)> previous_warn;
};

AppLog::AppLog(const AppLogOptions& o, std::ostream& stream) : impl_(std::make_unique<Impl>())
{
    Impl& m = *impl_;
    m.level = requested_level(o);
    auto out = std::make_shared<spdlog::sinks::ostream_sink_mt>(stream, true);
    // The one-line contract: "meshdiff: warning: ..." as the warnings always were.
    out->set_pattern(o.name + ": %l: %v");
    out->set_level(to_spdlog(o.quiet ? LogLevel::Error : m.level));
    std::vector<spdlog::sink_ptr> sinks{out};
    LogLevel lowest = o.quiet ? LogLevel::Error : m.level;
    if (!o.file.empty()) {
        const LogLevel file_level = std::min(m.level, LogLevel::Info);
        try {
            auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(o.file, false);
            file->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %v");
            file->set_level(to_spdlog(file_level));
            sinks.push_back(file);
            m.file = file;
        } catch (const spdlog::spdlog_ex& e) {
            throw IOError("--log-file " + escape_control(o.file) + ": " + e.what());
        }
        lowest = std::min(lowest, file_level);
    }
    if (o.keep_lines > 0) {
        m.ring = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(o.keep_lines);
        m.ring->set_pattern("%l: %v");
        m.ring->set_level(to_spdlog(std::min(m.level, LogLevel::Info)));
        sinks.push_back(m.ring);
        lowest = std::min(lowest, std::min(m.level, LogLevel::Info));
    }
    m.logger = std::make_shared<spdlog::logger>("meshdiff", sinks.begin(), sinks.end());
    m.logger->set_level(to_spdlog(lowest));
    m.logger->flush_on(spdlog::level::trace);
    auto logger = m.logger;
    m.previous_log = set_log_handler(
        [logger](LogLevel l, const std::string& line) { logger->log(to_spdlog(l), "{}", line); },
        lowest);
    m.previous_warn =
        set_warning_handler([logger](const std::string& line) { logger->warn("{}", line); });
}

AppLog::~AppLog()
{
    set_warning_handler(std::move(impl_->previous_warn));
    set_log_handler(std::move(impl_->previous_log.first), impl_->previous_log.second);
    impl_->logger->flush();
}

LogLevel AppLog::level() const
{
    return impl_->level;
}

void AppLog::to_file(LogLevel level, const std::string& line)
{
    if (impl_->file) {
        spdlog::logger only("meshdiff", impl_->file);
        only.set_level(spdlog::level::trace);
        only.log(to_spdlog(level), "{}", line);
        only.flush();
    }
}

std::vector<std::string> AppLog::recent() const
{
    if (!impl_->ring) {
        return {};
    }
    std::vector<std::string> lines = impl_->ring->last_formatted();
    for (auto& l : lines) {
        while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) {
            l.pop_back();
        }
    }
    return lines;
}

}  // namespace meshdiff::app

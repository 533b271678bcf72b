// SPDX-License-Identifier: MIT
// Key functions of the interfaces, so their vtables and RTTI live in core.
#include <algorithm>
#include <charconv>
#include <exception>
#include <string>

#include "meshdiff/errors.h"
#include "meshdiff/mapping.h"
#include "meshdiff/metric.h"
#include "meshdiff/progress.h"
#include "meshdiff/reader.h"
#include "meshdiff/simplifier.h"

namespace meshdiff {

Reader::~Reader() = default;
std::optional<MeshCounts> Reader::counts(const ReadInput&, std::uint64_t, const ParamSet&) const
{
    return std::nullopt;
}
void Reader::check_head(const ReadInput&, std::uint64_t, const ParamSet&) const {}

namespace {

//! The line an error of the reader contract names ("SOURCE:LINE: what"), or 0.
std::size_t error_line(std::string_view what, std::string_view source)
{
    if (what.substr(0, source.size()) != source || what.substr(source.size(), 1) != ":") {
        return 0;
    }
    std::size_t line = 0;
    const char* first = what.data() + source.size() + 1;
    const char* last = what.data() + what.size();
    const auto [end, ec] = std::from_chars(first, last, line);
    return ec == std::errc() && end != first && end < last && *end == ':' ? line : 0;
}

//! Whether `bytes` holds `run` control bytes in a row (not counting tab and line ends).
bool has_control_run(std::string_view bytes, std::size_t run)
{
    std::size_t n = 0;
    for (const char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        const bool control =
            (u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\v' && u != '\f') ||
            u == 0x7f;
        n = control ? n + 1 : 0;
        if (n >= run) {
            return true;
        }
    }
    return false;
}

//! Parses `bytes` as the head; \return the reader's error, to rethrow as it was, when it is
//! positioned before line `before` (0: anywhere). Parameter errors propagate at once.
std::exception_ptr positioned_error(const Reader& reader, const ReadInput& head,
                                    std::string_view bytes, const ParamSet& params,
                                    std::size_t before)
{
    Progress quiet;
    try {
        (void)reader.read(ReadInput{head.source, bytes, head.threads}, params, quiet);
    } catch (const Cancelled&) {
        throw;
    } catch (const Error& e) {
        if (dynamic_cast<const IOError*>(&e) == nullptr &&
            dynamic_cast<const InvalidInputError*>(&e) == nullptr) {
            throw;  // a parameter error is the same for the whole file
        }
        const std::size_t line = error_line(e.what(), head.source);
        if (line >= 1 && (before == 0 || line < before)) {
            return std::current_exception();
        }
    }
    return nullptr;
}

}  // namespace

void check_head_by_parsing(const Reader& reader, const ReadInput& head, const ParamSet& params)
{
    const std::string_view bytes = head.bytes;
    const std::size_t cut = bytes.rfind('\n');
    std::exception_ptr error;
    if (cut != std::string_view::npos) {
        const std::string_view lines = bytes.substr(0, cut + 1);
        const auto whole_lines =
            static_cast<std::size_t>(std::count(lines.begin(), lines.end(), '\n'));
        error = positioned_error(reader, head, lines, params, whole_lines);
    }
    if (!error && has_control_run(bytes, 4096)) {
        error = positioned_error(reader, head, bytes, params, 0);
    }
    if (error) {
        std::rethrow_exception(error);
    }
}

Writer::~Writer() = default;
void Writer::write_to(const TriangleMesh& mesh, const ParamSet& params, ByteSink& out) const
{
    out.append(write(mesh, params));
}
Metric::~Metric() = default;
MetricContributions Metric::contributions(const ParamSet&) const
{
    return {};
}
Mapping::~Mapping() = default;
Simplifier::~Simplifier() = default;
TargetSupport Simplifier::target_support(const ParamSet&) const
{
    return {};
}

Progress::Progress(Callback callback) : callback_(std::move(callback)) {}
Progress::~Progress() = default;

bool Progress::report(double fraction, std::string_view stage)
{
    if (callback_) {
        const std::lock_guard<std::mutex> lock(callback_mutex_);
        if (!callback_(fraction, stage)) {
            cancel();
        }
    }
    return !cancelled();
}

void Progress::check(double fraction, std::string_view stage)
{
    if (!report(fraction, stage)) {
        throw Cancelled("cancelled during " + std::string(stage));
    }
}

Progress& Progress::none()
{
    // note: a fresh object per thread, so a cancel() on it cannot leak into unrelated work.
    thread_local Progress quiet;
    return quiet;
}

}  // namespace meshdiff

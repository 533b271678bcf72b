// SPDX-License-Identifier: MIT
// Key functions of the interfaces, so their vtables and RTTI live in core.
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

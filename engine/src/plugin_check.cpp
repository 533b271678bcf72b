// SPDX-License-Identifier: MIT
// The contract kit's frame: loading the library, the checks every component shares, and the
// text report. The checks of each kind are in plugin_check_<kind>.cpp.
#include "meshdiff/engine/plugin_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/shapes.h"
#include "plugin_check_detail.h"

namespace meshdiff::engine {

namespace check {

void Recorder::check(const std::string& name, const std::function<Verdict()>& body)
{
    Verdict v;
    try {
        v = body();
    } catch (const std::exception& e) {
        v = bad(std::string("threw: ") + e.what());
    } catch (...) {
        v = bad("threw an exception that is not a std::exception");
    }
    report_.checks.push_back({component_, name, v.outcome, v.detail});
}

TriangleMesh kit_sphere(int subdivisions)
{
    return shapes::icosphere(1.0, subdivisions);
}

TriangleMesh kit_bumpy(int slices, int stacks, double amplitude)
{
    TriangleMesh m = shapes::uv_sphere(1.0, slices, stacks);
    for (Vec3& p : m.positions) {
        const double r =
            1 + amplitude * std::sin(7 * p.x + 1) * std::sin(5 * p.y + 2) * std::sin(3 * p.z + 3);
        p = r * p;
    }
    return m;
}

std::vector<int> kit_thread_counts()
{
    std::vector<int> t{1, 2, hardware_threads()};
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

bool same_value(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b)
{
    if (a.faces != b.faces || a.positions.size() != b.positions.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        const Vec3 &p = a.positions[i], &q = b.positions[i];
        if (!(same_value(p.x, q.x) && same_value(p.y, q.y) && same_value(p.z, q.z))) {
            return false;
        }
    }
    return true;
}

void check_progress_and_cancel(Recorder& rec, const std::function<void(Progress&)>& run)
{
    // "Runs longer than about 0.1 s" means in a Release build: AddressSanitizer's build runs
    // the same work 5-10 times slower, and the same components must be judged.
#ifdef __SANITIZE_ADDRESS__
    constexpr double slow_seconds = 1.0;
#else
    constexpr double slow_seconds = 0.1;
#endif
    double last = -1, first = -1;
    std::size_t reports = 0;
    double full_seconds = 0;
    bool ran = false;
    rec.check("progress reaches 100 % on the large input", [&] {
        Progress progress([&](double fraction, std::string_view) {
            if (reports++ == 0) {
                first = fraction;
            }
            last = std::max(last, fraction);
            return true;
        });
        const auto start = std::chrono::steady_clock::now();
        run(progress);
        full_seconds = seconds_since(start);
        ran = true;
        char buf[96];
        if (reports == 0) {
            std::snprintf(buf, sizeof buf,
                          "no progress reported in %.2f s (at least a final "
                          "100 %% is due)",
                          full_seconds);
            return bad(buf);
        }
        if (last < 0.999) {
            std::snprintf(buf, sizeof buf, "the last report said %.1f %%, not 100 %%", 100 * last);
            return bad(buf);
        }
        std::snprintf(buf, sizeof buf, "%zu reports in %.2f s", reports, full_seconds);
        return ok(buf);
    });
    rec.check("cancellation honoured on the large input", [&] {
        if (!ran) {
            return skip("the full run failed");
        }
        if (full_seconds <= slow_seconds) {
            return skip("the full run takes under " + std::to_string(slow_seconds).substr(0, 3) +
                        " s");
        }
        // Asked to stop at its first report, the component must end in Cancelled; and that
        // first report must come early by its own account (below half of the work), else
        // stopping there saves nothing. Judged on the component's reports, not on timings.
        Progress stop([](double, std::string_view) { return false; });
        const auto start = std::chrono::steady_clock::now();
        try {
            run(stop);
        } catch (const Cancelled&) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "stopped after %.3f s of a %.2f s run; first report at %.1f %%",
                          seconds_since(start), full_seconds, 100 * first);
            return first < 0.5 ? ok(buf)
                               : bad(std::string(buf) + ": it reports too late to be stopped");
        }
        char buf[128];
        std::snprintf(buf, sizeof buf,
                      "ran to the end (%.2f s) although the progress callback asked to stop",
                      seconds_since(start));
        return bad(buf);
    });
}

namespace {

// Checks beyond validate_info (which the registry ran, with every ParamSpec's range and
// default): what a widget needs from each parameter.
Verdict param_problems(const ComponentInfo& info)
{
    for (const ParamSpec& p : info.params) {
        if (p.type == ParamType::Choice && p.choices.size() < 2) {
            return bad("parameter " + p.key + ": a choice needs at least two choices");
        }
        if ((p.min && !std::isfinite(*p.min)) || (p.max && !std::isfinite(*p.max))) {
            return bad("parameter " + p.key + ": range not finite (a slider needs both ends)");
        }
    }
    try {
        (void)Registry::params_for(info, {});
    } catch (const std::exception& e) {
        return bad(std::string("defaults rejected: ") + e.what());
    }
    return ok(std::to_string(info.params.size()) + " parameters");
}

}  // namespace

}  // namespace check

bool PluginCheckReport::passed() const
{
    bool any_component = false;
    for (const auto& c : checks) {
        if (c.outcome == PluginCheck::Outcome::Failed) {
            return false;
        }
        any_component = any_component || c.component != library;
    }
    return any_component;
}

PluginCheckReport check_plugin(const std::filesystem::path& library,
                               const PluginCheckOptions& options)
{
    using namespace check;
    PluginCheckReport report;
    report.library = library.string();
    Registry reg;
    Recorder lib(report, report.library);
    lib.check("loads and registers", [&] {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(library, ec)) {
            return bad("no such file");
        }
        reg.load_library(library, "check-plugin");
        std::string errors;
        for (const auto& e : reg.load_errors()) {
            errors += (errors.empty() ? "" : "; ") + e.reason;
        }
        if (!errors.empty()) {
            return bad(errors);
        }
        if (reg.components().empty()) {
            return bad("registered no component");
        }
        return ok(std::to_string(reg.components().size()) + " components");
    });
    for (const ComponentInfo* info : reg.components()) {
        Recorder rec(report, info->id);
        rec.check("metadata and parameters valid", [&] { return param_problems(*info); });
        switch (info->kind) {
            case ComponentKind::Metric:
                check_metric(reg, *info, options, rec);
                break;
            case ComponentKind::Mapping:
                check_mapping(reg, *info, options, rec);
                break;
            case ComponentKind::Simplifier:
                check_simplifier(reg, *info, options, rec);
                break;
            case ComponentKind::Reader:
                check_reader(reg, *info, options, rec);
                break;
            case ComponentKind::Writer:
                break;  // checked with its reader (round trip)
        }
    }
    return report;
}

std::string format_plugin_check(const PluginCheckReport& report)
{
    std::ostringstream out;
    std::size_t failed = 0, skipped = 0;
    for (const auto& c : report.checks) {
        const char* tag = c.outcome == PluginCheck::Outcome::Passed   ? "PASS"
                          : c.outcome == PluginCheck::Outcome::Failed ? "FAIL"
                                                                      : "SKIP";
        failed += c.outcome == PluginCheck::Outcome::Failed;
        skipped += c.outcome == PluginCheck::Outcome::Skipped;
        out << tag << "  " << c.component << ": " << c.name;
        if (!c.detail.empty()) {
            out << " (" << c.detail << ")";
        }
        out << "\n";
    }
    out << (report.passed() ? "passed" : "FAILED") << ": " << report.library << ": "
        << report.checks.size() << " checks, " << failed << " failed, " << skipped << " skipped\n";
    return out.str();
}

}  // namespace meshdiff::engine

// SPDX-License-Identifier: MIT
// Shared pieces of the contract kit (plugin_check*.cpp): the verdict of one check, the recorder
// that files it under its component, the kit's input meshes and the timing of progress and
// cancellation.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "meshdiff/engine/plugin_check.h"
#include "meshdiff/mesh.h"
#include "meshdiff/progress.h"
#include "meshdiff/registry.h"

namespace meshdiff::engine::check {

//! What one check concluded; an empty detail on a pass.
struct Verdict
{
    PluginCheck::Outcome outcome = PluginCheck::Outcome::Passed;
    std::string detail;
};
inline Verdict ok(std::string note = {})
{
    return {PluginCheck::Outcome::Passed, std::move(note)};
}
inline Verdict bad(std::string why)
{
    return {PluginCheck::Outcome::Failed, std::move(why)};
}
inline Verdict skip(std::string why)
{
    return {PluginCheck::Outcome::Skipped, std::move(why)};
}

//! Files checks under one component; an exception out of a check is its failure.
class Recorder
{
public:
    Recorder(PluginCheckReport& report, std::string component)
        : report_(report), component_(std::move(component))
    {
    }
    void check(const std::string& name, const std::function<Verdict()>& body);

private:
    PluginCheckReport& report_;
    std::string component_;
};

//! The kit's inputs: a sphere (icosphere, 20·4^s faces) and a bumpy UV sphere that is not a
//! resampling of it (radius 1 + amp·sin(7x+1)·sin(5y+2)·sin(3z+3)), so that every metric has
//! something to measure.
TriangleMesh kit_sphere(int subdivisions);
TriangleMesh kit_bumpy(int slices, int stacks, double amplitude);

//! The thread counts a result must not depend on: 1, 2 and all cores (without repeats).
std::vector<int> kit_thread_counts();

//! NaN equals NaN: results are compared value by value.
bool same_value(double a, double b);
//! The same faces and, value by value, the same positions.
bool same_mesh(const TriangleMesh& a, const TriangleMesh& b);

//! Seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

//! \brief Runs `run(progress)` on the large input twice: once to record the progress reports and
//! the time, and, when that took more than 0.1 s, once with a Progress that asks to stop at its
//! first report, which must end in Cancelled well before the full time.
//! Files "progress reaches 100 %" and "cancellation honoured".
void check_progress_and_cancel(Recorder& rec, const std::function<void(Progress&)>& run);

// The checks of each kind (plugin_check_*.cpp); `reg` holds only the library under test.
void check_metric(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                  Recorder& rec);
void check_mapping(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                   Recorder& rec);
void check_simplifier(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                      Recorder& rec);
void check_reader(Registry& reg, const ComponentInfo& info, const PluginCheckOptions& options,
                  Recorder& rec);

}  // namespace meshdiff::engine::check

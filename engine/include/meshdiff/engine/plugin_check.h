// SPDX-License-Identifier: MIT
// The plugin contract kit: what every reader, metric, mapping and simplifier must do, checked on
// one plugin library. `meshdiff check-plugin FILE.so` prints it; <meshdiff/testing.h> turns it
// into GoogleTest failures. One implementation serves both.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace meshdiff::engine {

//! \brief One check of the kit on one component and what came of it.
struct PluginCheck
{
    enum class Outcome { Passed, Failed, Skipped };
    std::string component;  //!< the component id; the library path for the loading checks
    std::string name;       //!< "same result at 1, 2 and 4 threads"
    Outcome outcome = Outcome::Passed;
    std::string detail;  //!< why it failed or was skipped; a note on a loose declaration
};

struct PluginCheckOptions
{
    //! Sample files for the readers' checks (`--data DIR`): files of the reader's extensions in
    //! it are read and mutated. Readers that come with a writer also check their own output.
    std::filesystem::path data_dir;
    std::uint64_t seed = 1;  //!< the seed the metrics run with
    //! Run the checks on the large input (progress, cancellation). False: small inputs only.
    bool large = true;
};

struct PluginCheckReport
{
    std::string library;
    std::vector<PluginCheck> checks;
    //! True when the library loaded, registered at least one component, and no check failed.
    bool passed() const;
};

//! \brief Loads `library` into a registry of its own and runs the kit on every component it
//! registers:
//! - every component: metadata and ParamSpecs valid (defaults inside ranges, choices, units of
//!   declared columns from the known vocabulary); the same result at 1, 2 and all threads and
//!   twice with the same seed; progress reaches 100 % and cancellation is honoured when a run
//!   on the large input takes more than 0.1 s;
//! - metrics: zero against itself (fields other than the per-mesh values, change scalars,
//!   lower-is-better columns); fields sized to the mesh of their side; the difference of an
//!   overflowed or undefined operand is itself overflowed or undefined (DESIGN §3); every
//!   declared column, measure, figure and summary entry appears in the report;
//! - simplifiers: each target kind honoured within the declared tolerance (TargetSupport) or
//!   refused; the input unchanged; the output valid (indices in range, finite, no repeated
//!   corner, vertex origins in range);
//! - readers: a corpus of truncated, bit-flipped and hostile variants of their own writer's
//!   output and of `data_dir`'s files gives a mesh that passes check_mesh or one meshdiff error
//!   naming the source; no crash, no hang (run in a child process);
//! - mappings: colours finite and in [0, 1]; NaN and overflowed values drawn in legend colours
//!   of their own.
//! Never throws for a bad plugin: a failure to load is a failed check.
PluginCheckReport check_plugin(const std::filesystem::path& library,
                               const PluginCheckOptions& options = {});

//! The report as text, one line per check ("PASS", "FAIL", "SKIP"), then a verdict line.
std::string format_plugin_check(const PluginCheckReport& report);

}  // namespace meshdiff::engine

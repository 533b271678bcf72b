// SPDX-License-Identifier: MIT
// Runs the meshdiff command line in-process for tests that link meshdiff_cli_lib, against the
// plugins of this build.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "test_support.h"

namespace meshdiff::test {

//! What one in-process run of the CLI gave: its exit status and both streams.
struct CliRun
{
    int status;
    std::string out, err;
};

//! cli::run(args) with `--plugin-dir` set to this build's plugins.
inline CliRun run_cli(std::vector<std::string> args)
{
    args.push_back("--plugin-dir");
    args.push_back(plugin_dir().string());
    std::ostringstream out, err;
    const int status = cli::run(args, out, err);
    return {status, out.str(), err.str()};
}

}  // namespace meshdiff::test

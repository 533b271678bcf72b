// SPDX-License-Identifier: MIT
// One `meshdiff` command: its arguments, its own options and what it runs (DESIGN §2). Each
// command lives in its own cmd_*.cpp; cli.cpp parses the common options and dispatches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "meshdiff/component.h"
#include "meshdiff/output_files.h"
#include "meshdiff/params.h"
#include "meshdiff/progress.h"
#include "meshdiff/registry.h"
#include "meshdiff/render/renderer.h"

namespace meshdiff::cli {

namespace po = boost::program_options;

//! Thrown for bad usage (exit status 2).
struct UsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

//! What the user asked of one command: the common options, the positional arguments and the
//! parsed command options.
struct Invocation
{
    std::vector<std::string> args;
    std::vector<std::string> plugin_dirs;
    ParamOverrides overrides;
    int threads = 0;
    bool quiet = false;
    po::variables_map vm;
};

struct Command
{
    std::string name;
    std::string synopsis;  //!< "compare BASE OTHER [options]"
    std::string summary;   //!< one line for the global help
    std::string examples;  //!< lines shown by `meshdiff COMMAND --help`
    std::size_t n_args = 0;
    std::string args_text;  //!< "BASE and OTHER", for the usage error
    //! Adds the command's own options (the common ones are added by cli.cpp).
    std::function<void(po::options_description&)> add_options;
    //! The component kinds it uses, so that plugins of other kinds are not loaded; empty: all.
    std::function<std::vector<ComponentKind>(const Invocation&)> kinds;
    std::function<int(Registry&, const Invocation&, std::ostream& out)> run;
};

Command plugins_command();
Command info_command();
Command compare_command();
Command simplify_command();
Command study_command();
Command demo_command();
Command render_command();
Command check_plugin_command();
Command new_plugin_command();

//! A string option's value, if given.
std::optional<std::string> string_option(const Invocation& in, const char* key);

//! A whole number in [0, 2^64-1] ("--seed -1" is refused, not wrapped). \throw UsageError.
std::uint64_t parse_unsigned(const std::string& text, const char* option);
//! A positive byte count with an optional K, M, G or T (powers of 1024). \throw UsageError.
std::uint64_t parse_byte_count(const std::string& text, const char* option);

//! \brief check_outputs (output_files.h) as usage errors: a run's outputs are checked before the
//! work starts, against its inputs and each other. \throw UsageError.
void check_output_paths(const std::vector<InputSource>& inputs,
                        const std::vector<OutputTarget>& outputs);

//! Progress on stderr, only when it is a terminal and --quiet is not given.
Progress make_progress(const Invocation& in);

//! --view and --size, shared by render and compare --images. \throw UsageError.
std::optional<std::pair<double, double>> view_option(const Invocation& in);
std::optional<std::pair<int, int>> size_option(const Invocation& in);
std::optional<render::Shading> shading_option(const Invocation& in);

//! --mapping, --view, --size (with its help text) and --shading.
void add_picture_options(po::options_description& d, const char* size_help);

}  // namespace meshdiff::cli

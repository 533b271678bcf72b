// SPDX-License-Identifier: MIT
// Dispatch: the common options (DESIGN §2), one options_description per command, plugin loading
// and the one-line error contract.
#include "cli.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "app_log.h"
#include "meshdiff/errors.h"
#include "meshdiff/log.h"
#include "meshdiff/limits.h"
#include "meshdiff/warnings.h"
#include "meshdiff/engine/render_picture.h"
#include "meshdiff/version.h"
#include "command.h"
#include "progress_bar.h"

namespace meshdiff::cli {

namespace fs = std::filesystem;

std::optional<std::string> string_option(const Invocation& in, const char* key)
{
    if (!in.vm.count(key)) {
        return std::nullopt;
    }
    return in.vm[key].as<std::string>();
}

Progress make_progress(const Invocation& in)
{
    if (in.quiet || !isatty(STDERR_FILENO)) {
        return Progress();
    }
    const auto start = std::chrono::steady_clock::now();
    // std::cerr: the terminal itself (run()'s `err` may be a test's stream, and then stderr is
    // not a terminal anyway).
    return Progress(ProgressBar(std::cerr, [start] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }));
}

std::optional<std::pair<double, double>> view_option(const Invocation& in)
{
    try {
        const auto text = string_option(in, "view");
        return text ? std::optional(engine::parse_view(*text)) : std::nullopt;
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    }
}

std::optional<std::pair<int, int>> size_option(const Invocation& in)
{
    try {
        const auto text = string_option(in, "size");
        return text ? std::optional(engine::parse_size(*text)) : std::nullopt;
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    }
}

std::optional<render::Shading> shading_option(const Invocation& in)
{
    try {
        const auto text = string_option(in, "shading");
        return text ? std::optional(render::parse_shading(*text)) : std::nullopt;
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    }
}

void add_picture_options(po::options_description& d, const char* size_help)
{
    d.add_options()("mapping", po::value<std::string>(),
                    "mapping id or short name (default rainbow; coolwarm for signed fields)")(
        "view", po::value<std::string>(), "AZIMUTH,ELEVATION in degrees (30,20)")(
        "size", po::value<std::string>(), size_help)(
        "shading", po::value<std::string>(),
        "flat, smooth (default), wireframe or wireframe-shaded");
}

std::uint64_t parse_unsigned(const std::string& text, const char* option)
{
    // Boost's lexical_cast reads "-1" into an unsigned as 2^64-1: only digits are a count.
    const bool digits =
        !text.empty() && text.size() <= 20 &&
        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
    if (!digits || errno == ERANGE || *end != '\0') {
        throw UsageError(std::string(option) +
                         " expects a whole number in [0, 18446744073709551615], got '" + text +
                         "'");
    }
    return v;
}

std::uint64_t parse_byte_count(const std::string& text, const char* option)
{
    std::string digits = text;
    int shift = 0;
    if (!digits.empty()) {
        switch (digits.back()) {
            case 'k':
            case 'K':
                shift = 10;
                break;
            case 'm':
            case 'M':
                shift = 20;
                break;
            case 'g':
            case 'G':
                shift = 30;
                break;
            case 't':
            case 'T':
                shift = 40;
                break;
            default:
                break;
        }
    }
    if (shift) {
        digits.pop_back();
    }
    const std::uint64_t v = parse_unsigned(digits, option);
    if (v == 0 || v > (~std::uint64_t{0} >> shift)) {
        throw UsageError(std::string(option) +
                         " expects a positive byte count such as 500M or 2G, got '" + text + "'");
    }
    return v << shift;
}

void check_output_paths(const std::vector<InputSource>& inputs,
                        const std::vector<OutputTarget>& outputs)
{
    try {
        check_outputs(inputs, outputs);
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    } catch (const IOError& e) {
        throw UsageError(e.what());
    }
}

namespace {

//! An error's one line; a filesystem error's "filesystem error: cannot create directories: No
//! such file or directory [/proc/x]" as "/proc/x: cannot create directories: No such file ...".
std::string error_text(const std::exception& e)
{
    const auto* fe = dynamic_cast<const fs::filesystem_error*>(&e);
    if (!fe) {
        return e.what();
    }
    std::string what = fe->what();
    const std::string prefix = "filesystem error: ";
    if (what.rfind(prefix, 0) == 0) {
        what = what.substr(prefix.size());
    }
    if (const auto bracket = what.find(" ["); bracket != std::string::npos) {
        what = what.substr(0, bracket);
    }
    return (fe->path1().empty() ? "" : fe->path1().string() + ": ") + what;
}

double since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string seconds_text(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g s", s);
    return text;
}

const std::vector<Command>& commands()
{
    static const std::vector<Command> all = {
        plugins_command(),  info_command(),         compare_command(),
        simplify_command(), study_command(),        render_command(),
        demo_command(),     check_plugin_command(), new_plugin_command()};
    return all;
}

po::options_description common_options()
{
    po::options_description d("common options");
    d.add_options()("help,h", "show this help")(
        "plugin-dir", po::value<std::vector<std::string>>()->composing(),
        "also load plugins from DIR (repeatable); MESHDIFF_PLUGIN_PATH is read too")(
        "set", po::value<std::vector<std::string>>()->composing(),
        "ID.key=value: set a component parameter, e.g. --set reader.stl.weld=false")(
        "threads", po::value<int>()->default_value(0),
        "threads (0 = all cores; at most 64 per core and 1024)")(
        "max-input-bytes", po::value<std::string>(),
        "largest input a reader may read or inflate, e.g. 2G (default: half of --max-memory)")(
        "max-memory", po::value<std::string>(),
        "most memory the run may use, e.g. 8G (default: the memory available now); a run "
        "estimated above it stops before loading its inputs, with the estimate")(
        "quiet,q", po::bool_switch(), "no progress, warnings or log lines; errors only")(
        "verbose,v", po::bool_switch(), "log at debug level: plugin loading, timings")(
        "log-level", po::value<std::string>(),
        "trace, debug, info, warn (default) or error; MESHDIFF_LOG=LEVEL does the same")(
        "log-file", po::value<std::string>(),
        "append the log to FILE, timestamped, at the level but at least info");
    return d;
}

po::options_description command_options(const Command& c)
{
    po::options_description d(c.name + " options");
    if (c.add_options) {
        c.add_options(d);
    }
    return d;
}

std::string global_usage()
{
    std::ostringstream s;
    s << "usage: meshdiff COMMAND [options]   (meshdiff COMMAND --help: that command's options)\n"
         "\ncommands:\n";
    for (const Command& c : commands()) {
        s << "  " << c.synopsis << "\n      " << c.summary << "\n";
    }
    s << "\nMESH is a file (.off .obj .ply .stl .wrl .iv, optionally .gz) or a generator URI such "
         "as\ngen:icosphere?subdivisions=4, gen:torus?major=1&minor=0.3, "
         "gen:isosurface?resolution=60.\n\n"
      << common_options();
    return s.str();
}

std::string command_usage(const Command& c)
{
    std::ostringstream s;
    s << "usage: meshdiff " << c.synopsis << "\n  " << c.summary << "\n\n"
      << command_options(c) << "\n"
      << common_options();
    if (!c.examples.empty()) {
        s << "\nexamples:\n" << c.examples;
    }
    return s.str();
}

//! The command's kinds plus the kind of every --set key; a short key ("quadric.schedule") may
//! name any kind, so then every kind loads.
std::vector<ComponentKind> kinds_for(const Command& c, const Invocation& in)
{
    std::vector<ComponentKind> kinds = c.kinds ? c.kinds(in) : std::vector<ComponentKind>{};
    if (kinds.empty()) {
        return kinds;
    }
    for (const auto& [key, value] : in.overrides) {
        const std::optional<ComponentKind> kind = kind_of_id(key);
        if (!kind) {
            return {};
        }
        if (std::find(kinds.begin(), kinds.end(), *kind) == kinds.end()) {
            kinds.push_back(*kind);
        }
    }
    return kinds;
}

//! Parses the arguments after the command name. \return nullopt when --help was shown.
std::optional<Invocation> parse(const Command& c, const std::vector<std::string>& args,
                                std::ostream& out)
{
    po::options_description all = common_options();
    all.add(command_options(c));
    po::options_description hidden;
    hidden.add_options()("args", po::value<std::vector<std::string>>());
    po::options_description parsed_options;
    parsed_options.add(all).add(hidden);
    po::positional_options_description pos;
    pos.add("args", -1);
    Invocation in;
    try {
        po::store(po::command_line_parser(args).options(parsed_options).positional(pos).run(),
                  in.vm);
        po::notify(in.vm);
    } catch (const po::unknown_option& e) {
        throw UsageError(c.name + " does not take " + e.get_option_name());
    } catch (const po::error& e) {
        throw UsageError(c.name + ": " + e.what());
    }
    if (in.vm.count("help")) {
        out << command_usage(c);
        return std::nullopt;
    }
    if (in.vm.count("args")) {
        in.args = in.vm["args"].as<std::vector<std::string>>();
    }
    if (in.args.size() != c.n_args) {
        throw UsageError(c.name + " expects " + c.args_text);
    }
    if (in.vm.count("plugin-dir")) {
        in.plugin_dirs = in.vm["plugin-dir"].as<std::vector<std::string>>();
    }
    if (in.vm.count("set")) {
        for (const auto& kv : in.vm["set"].as<std::vector<std::string>>()) {
            const auto eq = kv.find('=');
            const auto dot = kv.find('.');
            if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
                throw UsageError("--set expects ID.key=value, got '" + kv + "'");
            }
            in.overrides[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
    }
    in.threads = in.vm["threads"].as<int>();
    in.quiet = in.vm["quiet"].as<bool>();
    try {
        checked_threads(in.threads);
    } catch (const ParamError& e) {
        throw UsageError(e.what());
    }
    if (const auto limit = string_option(in, "max-input-bytes")) {
        set_max_input_bytes(parse_byte_count(*limit, "--max-input-bytes"));
    }
    if (const auto limit = string_option(in, "max-memory")) {
        set_max_memory(parse_byte_count(*limit, "--max-memory"));
    }
    return in;
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    std::string name = "meshdiff";
    // Outside the try: the final error line goes to the log file too.
    std::optional<app::AppLog> app_log;
    try {
        if (args.empty()) {
            throw UsageError("no command given");
        }
        if (args[0] == "--help" || args[0] == "-h") {
            out << global_usage();
            return Success;
        }
        if (args[0] == "--version") {
            out << "meshdiff " << version() << "\n";
            return Success;
        }
        const auto c = std::find_if(commands().begin(), commands().end(),
                                    [&](const Command& x) { return x.name == args[0]; });
        if (c == commands().end()) {
            throw UsageError(args[0].rfind('-', 0) == 0
                                 ? "the command comes first: meshdiff COMMAND " + args[0] + " ..."
                                 : "unknown command '" + args[0] + "'");
        }
        name = "meshdiff " + c->name;
        // --max-input-bytes and --max-memory are process-wide: back to the defaults when the
        // command ends (tests and the GUI run several commands in one process).
        struct InputLimitScope
        {
            ~InputLimitScope()
            {
                set_max_input_bytes(0);
                set_max_memory(0);
            }
        } input_limit_scope;
        const auto parsed = parse(*c, {args.begin() + 1, args.end()}, out);
        if (!parsed) {
            return Success;
        }
        const Invocation& in = *parsed;
        // Warnings (input read but not wholly used) and the log go to `err` through spdlog, one
        // line each, and to --log-file; the previous handlers come back when the command ends.
        app::AppLogOptions lo;
        lo.level = string_option(in, "log-level").value_or("");
        lo.verbose = in.vm["verbose"].as<bool>();
        lo.quiet = in.quiet;
        lo.file = string_option(in, "log-file").value_or("");
        if (!lo.file.empty()) {
            // Appended to, never replaced; still never an input of the command.
            std::vector<InputSource> inputs;
            for (const auto& a : in.args) {
                inputs.push_back({"an argument", a});
            }
            check_output_paths(inputs, {{"--log-file", lo.file}});
        }
        try {
            app_log.emplace(lo, err);
        } catch (const ParamError& e) {
            throw UsageError(e.what());
        }
        log_message(LogLevel::Info, name + " " + std::string(version()));
        const auto started = std::chrono::steady_clock::now();
        Registry reg;
        std::vector<fs::path> extra(in.plugin_dirs.begin(), in.plugin_dirs.end());
        const std::vector<ComponentKind> kinds = kinds_for(*c, in);
        reg.load_default_folders(extra, kinds);
        for (const auto& d : in.plugin_dirs) {
            if (!fs::is_directory(d)) {
                throw UsageError("--plugin-dir " + d + ": no such folder");
            }
        }
        for (const auto& e : reg.load_errors()) {
            const std::string line = "plugin " + e.path + ": " + e.reason;
            if (in.quiet && c->name == "plugins") {
                err << "meshdiff: warning: " << escape_control(line) << "\n";
            } else {
                log_message(LogLevel::Warn, line);
            }
        }
        log_message(LogLevel::Debug, std::to_string(reg.components().size()) +
                                         " components loaded in " + seconds_text(since(started)));
        try {
            reg.check_overrides(in.overrides);
        } catch (const ParamError& e) {
            throw ParamError(std::string("--set ") + e.what());
        }
        const int rc = c->run(reg, in, out);
        log_message(LogLevel::Info, name + " took " + seconds_text(since(started)));
        return rc;
    } catch (const UsageError& e) {
        err << "meshdiff: " << escape_control(e.what()) << " (see " << name << " --help)\n";
        return Usage;
    } catch (const Cancelled&) {
        err << "meshdiff: cancelled\n";
        return Failure;
    } catch (const std::bad_alloc&) {
        // Loading names the file and stage itself; this is the rest of the run.
        err << "meshdiff: error: " << name << ": out of memory\n";
        return Failure;
    } catch (const std::exception& e) {
        // Escaped: a newline in a file name or plugin id must not forge a second line.
        const std::string line = escape_control(error_text(e));
        err << "meshdiff: error: " << line << "\n";
        if (app_log) {
            app_log->to_file(LogLevel::Error, line);
        }
        return Failure;
    }
}

}  // namespace meshdiff::cli

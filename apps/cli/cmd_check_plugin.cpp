// SPDX-License-Identifier: MIT
// `meshdiff check-plugin FILE.so [--data DIR]`: the plugin contract kit on one library
// (meshdiff/engine/plugin_check.h), one line per check, exit 1 when any check fails.
#include <filesystem>

#include "meshdiff/engine/plugin_check.h"
#include "command.h"

namespace meshdiff::cli {

Command check_plugin_command()
{
    return {.name = "check-plugin",
            .synopsis = "check-plugin FILE.so [--data DIR] [--quick]",
            .summary = "check one plugin library against the contract every plugin must meet",
            .examples =
                "  meshdiff check-plugin build/plugins/metric.normal_angle.so\n"
                "  meshdiff check-plugin lib/meshdiff/plugins/reader.ply.so --data "
                "../shared/data\n",
            .n_args = 1,
            .args_text = "one plugin FILE.so",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("data", po::value<std::string>(),
                                    "sample files for a reader's checks: the files of its "
                                    "extensions in DIR are read and mutated")(
                        "quick", po::bool_switch(),
                        "skip the large input (progress and cancellation checks)");
                },
            // The library under test loads into a registry of its own; the host needs none.
            .kinds = [](const Invocation&) { return std::vector{ComponentKind::Writer}; },
            .run =
                [](Registry&, const Invocation& in, std::ostream& out) {
                    engine::PluginCheckOptions o;
                    if (const auto d = string_option(in, "data")) {
                        if (!std::filesystem::is_directory(*d)) {
                            throw UsageError("--data " + *d + ": no such folder");
                        }
                        o.data_dir = *d;
                    }
                    o.large = !in.vm["quick"].as<bool>();
                    const auto report = engine::check_plugin(in.args[0], o);
                    out << engine::format_plugin_check(report);
                    return report.passed() ? 0 : 1;
                }};
}

}  // namespace meshdiff::cli

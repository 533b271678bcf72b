// SPDX-License-Identifier: MIT
// `meshdiff new-plugin KIND NAME [--dir D]`: a plugin folder that builds as it is against an
// installed meshdiff: CMakeLists.txt (find_package(meshdiff)), plugin.cpp, the algorithm as
// NAME.h/.cpp and NAME_test.cpp (its own tests and the contract kit). The files are the
// templates of sdk/templates/, compiled into the CLI (plugin_templates.cpp, generated).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

#include "meshdiff/mesh_io.h"
#include "command.h"

namespace meshdiff::cli {

//! The templates: relative path ("metric/plugin.cpp", "CMakeLists.txt.in") and text.
extern const std::vector<std::pair<std::string, std::string>>& plugin_templates();

namespace {

namespace fs = std::filesystem;

std::string replace_all(std::string s, const std::string& from, const std::string& to)
{
    for (std::size_t at = s.find(from); at != std::string::npos;
         at = s.find(from, at + to.size())) {
        s.replace(at, from.size(), to);
    }
    return s;
}

const std::string* find_template(const std::string& path)
{
    for (const auto& [p, text] : plugin_templates()) {
        if (p == path) {
            return &text;
        }
    }
    return nullptr;
}

}  // namespace

Command new_plugin_command()
{
    return {
        .name = "new-plugin",
        .synopsis = "new-plugin KIND NAME [--dir D]",
        .summary =
            "write a plugin folder (reader, metric, mapping, simplifier) that builds "
            "against the installed meshdiff",
        .examples =
            "  meshdiff new-plugin metric normal_angle\n"
            "  meshdiff new-plugin simplifier my_decimator --dir ~/src/my_decimator\n",
        .n_args = 2,
        .args_text = "KIND (reader, metric, mapping or simplifier) and NAME",
        .add_options =
            [](po::options_description& d) {
                d.add_options()("dir", po::value<std::string>(),
                                "the folder to write (default: ./NAME); must not exist or be "
                                "empty");
            },
        .kinds = [](const Invocation&) { return std::vector{ComponentKind::Writer}; },
        .run =
            [](Registry&, const Invocation& in, std::ostream& out) {
                const std::string& kind = in.args[0];
                const std::string& name = in.args[1];
                if (kind != "reader" && kind != "metric" && kind != "mapping" &&
                    kind != "simplifier") {
                    throw UsageError("KIND must be reader, metric, mapping or simplifier, got '" +
                                     kind + "'");
                }
                if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]*")) || name.size() > 48) {
                    throw UsageError("NAME must be snake_case (a-z, 0-9, _; at most 48), got '" +
                                     name + "'");
                }
                const fs::path dir = string_option(in, "dir").value_or(name);
                std::error_code ec;
                if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) {
                    throw UsageError(dir.string() + ": exists and is not an empty folder");
                }
                // CamelCase for the class, words for the display name.
                std::string camel, title;
                bool up = true;
                for (char c : name) {
                    if (c == '_') {
                        up = true;
                        title += ' ';
                        continue;
                    }
                    camel +=
                        up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
                    title += title.empty()
                                 ? static_cast<char>(std::toupper(static_cast<unsigned char>(c)))
                                 : c;
                    up = false;
                }
                auto fill = [&](std::string text) {
                    // The templates are valid C++ (clang-format keeps them so) with these
                    // placeholders.
                    text = replace_all(std::move(text), "TemplateName", camel);
                    text = replace_all(std::move(text), "template_name", name);
                    text = replace_all(std::move(text), "template_kind", kind);
                    return replace_all(std::move(text), "Template Title", title);
                };
                const std::vector<std::pair<std::string, std::string>> files = {
                    {"CMakeLists.txt.in", "CMakeLists.txt"},
                    {kind + "/plugin.cpp", "plugin.cpp"},
                    {kind + "/algo.h", name + ".h"},
                    {kind + "/algo.cpp", name + ".cpp"},
                    {kind + "/algo_test.cpp", name + "_test.cpp"}};
                fs::create_directories(dir);
                for (const auto& [from, to] : files) {
                    const std::string* text = find_template(from);
                    if (!text) {
                        throw Error("new-plugin: template " + from + " missing from this build");
                    }
                    const char* spdx = to == "CMakeLists.txt" ? "# SPDX-License-Identifier: MIT\n"
                                                              : "// SPDX-License-Identifier: MIT\n";
                    write_file_atomic(dir / to, spdx + fill(*text));
                }
                out << "wrote " << kind << "." << name << " in " << dir.string() << ":\n";
                for (const auto& [from, to] : files) {
                    out << "  " << (dir / to).string() << "\n";
                }
                out << "build it:  cmake -S " << dir.string() << " -B " << dir.string()
                    << "/build -DCMAKE_PREFIX_PATH=<meshdiff prefix> && cmake --build "
                    << dir.string() << "/build && ctest --test-dir " << dir.string() << "/build\n"
                    << "use it:    meshdiff plugins --plugin-dir " << dir.string()
                    << "/build/plugins\n";
                return 0;
            }};
}

}  // namespace meshdiff::cli

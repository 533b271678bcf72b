// SPDX-License-Identifier: MIT
// `meshdiff plugins [--json]`: every loaded component with its parameters.
#include <nlohmann/json.hpp>

#include "command.h"

namespace meshdiff::cli {

namespace {

using json = nlohmann::ordered_json;

json param_json(const ParamSpec& s)
{
    json j;
    j["key"] = s.key;
    j["label"] = s.label;
    j["type"] = std::string(to_string(s.type));
    std::visit([&](const auto& v) { j["default"] = v; }, s.default_value);
    j["min"] = s.min ? json(*s.min) : json(nullptr);
    j["max"] = s.max ? json(*s.max) : json(nullptr);
    if (!s.choices.empty()) {
        j["choices"] = s.choices;
    }
    j["unit"] = std::string(to_string(s.unit));
    j["help"] = s.help;
    j["advanced"] = s.advanced;
    return j;
}

void print_json(const Registry& reg, std::ostream& out)
{
    json list = json::array();
    for (const auto* c : reg.components()) {
        json j;
        j["id"] = c->id;
        j["kind"] = std::string(to_string(c->kind));
        j["name"] = c->display_name;
        j["description"] = c->description;
        j["version"] = c->version;
        j["library"] = reg.origin(*c);
        j["source"] = reg.origin_source(*c);
        if (!c->extensions.empty()) {
            j["extensions"] = c->extensions;
        }
        if (!c->schemes.empty()) {
            j["schemes"] = c->schemes;
        }
        j["params"] = json::array();
        for (const auto& p : c->params) {
            j["params"].push_back(param_json(p));
        }
        list.push_back(j);
    }
    json errors = json::array();
    for (const auto& e : reg.load_errors()) {
        errors.push_back({{"path", e.path}, {"reason", e.reason}});
    }
    out << json{{"components", list}, {"load_errors", errors}}.dump(2) << "\n";
}

// The folders searched, in order, and whether each exists: where a new plugin has to go.
void print_folders(const std::vector<Registry::Folder>& folders, std::ostream& out)
{
    out << "\nplugin folders, in load order:\n";
    for (const auto& f : folders) {
        std::error_code ec;
        out << "  " << f.path.string() << " (" << f.source << ")"
            << (std::filesystem::is_directory(f.path, ec) ? "" : " (absent)") << "\n";
    }
}

void print_text(const Registry& reg, std::ostream& out)
{
    std::optional<ComponentKind> kind;
    for (const auto* c : reg.components()) {
        if (kind != c->kind) {
            kind = c->kind;
            out << (c == reg.components().front() ? "" : "\n") << to_string(c->kind) << "s:\n";
        }
        out << "  " << c->id << "  " << c->display_name << " (" << c->version << ")";
        for (const auto& e : c->extensions) {
            out << " " << e;
        }
        for (const auto& s : c->schemes) {
            out << " " << s << ":";
        }
        out << "\n      " << c->description << "\n";
        const std::string& source = reg.origin_source(*c);
        out << "      from " << reg.origin(*c) << (source.empty() ? "" : " (" + source + ")")
            << "\n";
        for (const auto& p : c->params) {
            out << "      --set " << c->short_name() << "." << p.key << "="
                << format_param(p.default_value) << "  [" << to_string(p.type);
            if (p.min || p.max) {
                out << " " << (p.min ? format_param(*p.min) : "") << ".."
                    << (p.max ? format_param(*p.max) : "");
            }
            for (std::size_t i = 0; i < p.choices.size(); ++i) {
                out << (i ? "|" : " ") << p.choices[i];
            }
            if (p.unit != Unit::None) {
                out << ", " << to_string(p.unit);
            }
            out << "]  " << p.help << "\n";
        }
    }
}

}  // namespace

Command plugins_command()
{
    return {.name = "plugins",
            .synopsis = "plugins [--json]",
            .summary = "every loaded component: kind, id, description, parameters",
            .examples = "  meshdiff plugins\n  meshdiff plugins --json --plugin-dir ./my-plugins\n",
            .n_args = 0,
            .args_text = "no arguments",
            .add_options =
                [](po::options_description& d) {
                    d.add_options()("json", po::bool_switch(), "machine-readable output");
                },
            .kinds = {},
            .run =
                [](Registry& reg, const Invocation& in, std::ostream& out) {
                    if (in.vm["json"].as<bool>()) {
                        print_json(reg, out);
                    } else {
                        print_text(reg, out);
                        print_folders(Registry::plugin_folders(
                                          {in.plugin_dirs.begin(), in.plugin_dirs.end()}),
                                      out);
                    }
                    return 0;
                }};
}

}  // namespace meshdiff::cli

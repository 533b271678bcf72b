// SPDX-License-Identifier: MIT
#include "meshdiff/component.h"

#include <cctype>

#include "meshdiff/errors.h"

namespace meshdiff {

std::string_view to_string(ComponentKind kind)
{
    switch (kind) {
        case ComponentKind::Reader:
            return "reader";
        case ComponentKind::Writer:
            return "writer";
        case ComponentKind::Metric:
            return "metric";
        case ComponentKind::Mapping:
            return "mapping";
        case ComponentKind::Simplifier:
            return "simplifier";
    }
    return "?";
}

std::string_view id_prefix(ComponentKind kind)
{
    return to_string(kind);
}

std::optional<ComponentKind> kind_of_id(std::string_view id)
{
    const auto dot = id.find('.');
    if (dot == std::string_view::npos) {
        return std::nullopt;
    }
    for (ComponentKind k : {ComponentKind::Reader, ComponentKind::Writer, ComponentKind::Metric,
                            ComponentKind::Mapping, ComponentKind::Simplifier}) {
        if (id.substr(0, dot) == id_prefix(k)) {
            return k;
        }
    }
    return std::nullopt;
}

std::string_view ComponentInfo::short_name() const
{
    const auto dot = id.find('.');
    return dot == std::string::npos ? std::string_view(id) : std::string_view(id).substr(dot + 1);
}

void validate_info(const ComponentInfo& info)
{
    auto fail = [&](const std::string& what) {
        throw ParamError((info.id.empty() ? std::string("<no id>") : info.id) + ": " + what);
    };
    const std::string prefix = std::string(id_prefix(info.kind)) + ".";
    if (info.id.rfind(prefix, 0) != 0 || info.id.size() == prefix.size()) {
        fail("id must be '" + prefix + "NAME'");
    }
    for (char c : info.id) {
        if (!(std::islower(static_cast<unsigned char>(c)) ||
              std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '_')) {
            fail("id must be dotted lower case");
        }
    }
    if (!(info.bytes_per_face >= 0 && info.bytes_per_face < 1e6)) {
        fail("bytes_per_face must be in [0, 1e6)");
    }
    if (info.display_name.empty()) {
        fail("empty display name");
    }
    if (info.description.empty()) {
        fail("empty description");
    }
    if (info.version.empty()) {
        fail("empty version");
    }
    if (info.kind == ComponentKind::Reader && info.extensions.empty() && info.schemes.empty()) {
        fail("a reader needs file extensions or URI schemes");
    }
    if (info.kind == ComponentKind::Writer && info.extensions.empty()) {
        fail("a writer needs file extensions");
    }
    for (const auto& e : info.extensions) {
        if (e.size() < 2 || e[0] != '.') {
            fail("extension '" + e + "' must start with a dot");
        }
    }
    try {
        validate_specs(info.params);
    } catch (const ParamError& e) {
        fail(std::string("parameter ") + e.what());
    }
}

}  // namespace meshdiff

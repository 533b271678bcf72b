// SPDX-License-Identifier: MIT
#include "ply_layout.h"

namespace meshdiff::ply::detail {

Slot make_slot(const Element& e, const Property& p, Role role)
{
    Slot s;
    s.role = role;
    s.type = p.type;
    s.list = p.list;
    s.count_type = p.count_type;
    s.what = e.name + (p.list ? " list '" : " property '") + p.name + "'";
    return s;
}

std::optional<Role> vertex_role(std::string_view name)
{
    struct Name
    {
        std::string_view name;
        Role role;
    };
    static constexpr Name names[] = {{"x", Role::X},
                                     {"y", Role::Y},
                                     {"z", Role::Z},
                                     {"nx", Role::Nx},
                                     {"ny", Role::Ny},
                                     {"nz", Role::Nz},
                                     {"red", Role::Red},
                                     {"green", Role::Green},
                                     {"blue", Role::Blue},
                                     {"alpha", Role::Alpha},
                                     {"diffuse_red", Role::Red},
                                     {"diffuse_green", Role::Green},
                                     {"diffuse_blue", Role::Blue},
                                     {"diffuse_alpha", Role::Alpha}};
    for (const Name& n : names) {
        if (n.name == name) {
            return n.role;
        }
    }
    return std::nullopt;
}

Layout vertex_layout(const Element& e, const std::string& source)
{
    Layout out;
    bool has[10] = {};
    for (const Property& p : e.props) {
        if (const std::optional<Role> role = vertex_role(p.name); role && !p.list) {
            has[static_cast<int>(*role)] = true;
        }
    }
    // Alpha alone is no colour; keep it as a field then.
    const bool colors = has[static_cast<int>(Role::Red)] || has[static_cast<int>(Role::Green)] ||
                        has[static_cast<int>(Role::Blue)];
    for (const Property& p : e.props) {
        if (p.list) {
            if (vertex_role(p.name)) {
                fail_at(source, e.line, "vertex property '" + p.name + "' must not be a list");
            }
            out.slots.push_back(make_slot(e, p, Role::Skip));
            continue;
        }
        std::optional<Role> role = vertex_role(p.name);
        if (role && *role >= Role::Red && !colors) {
            role.reset();
        }
        if (!role) {
            Slot s = make_slot(e, p, Role::Field);
            s.field = out.fields.size();
            out.fields.push_back(p.name);
            out.slots.push_back(std::move(s));
            continue;
        }
        Slot s = make_slot(e, p, *role);
        if (*role >= Role::Red) {
            out.colors = true;
            // Integer channels are 0..max of their range in practice only for 16 bits; 8-bit
            // and (rare) 32-bit integer colours are 0..255.
            s.scale = !is_integer(p.type)                                 ? 1.0
                      : (p.type == Type::UInt16 || p.type == Type::Int16) ? 1.0 / 65535.0
                                                                          : 1.0 / 255.0;
        } else if (*role >= Role::Nx) {
            out.normals = true;
        }
        out.slots.push_back(std::move(s));
    }
    for (const char* axis : {"x", "y", "z"}) {
        if (!has[static_cast<int>(*vertex_role(axis))]) {
            fail_at(source, e.line,
                    std::string("the vertex element has no '") + axis + "' property");
        }
    }
    return out;
}

Layout index_layout(const Element& e, const std::string& source, bool with_fields)
{
    Layout out;
    bool have_indices = false;
    for (const Property& p : e.props) {
        const bool is_index = p.name == "vertex_indices" || p.name == "vertex_index";
        if (is_index && !have_indices) {
            if (!p.list) {
                fail_at(source, e.line,
                        "'" + p.name + "' of element '" + e.name + "' must be a list");
            }
            if (!is_integer(p.type)) {
                fail_at(source, e.line,
                        "'" + p.name + "' of element '" + e.name + "' must have an integer type");
            }
            out.slots.push_back(make_slot(e, p, Role::Indices));
            have_indices = true;
        } else if (with_fields && !p.list) {
            Slot s = make_slot(e, p, Role::Field);
            s.field = out.fields.size();
            out.fields.push_back(p.name);
            out.slots.push_back(std::move(s));
        } else {
            out.slots.push_back(make_slot(e, p, Role::Skip));
        }
    }
    if (!have_indices) {
        fail_at(source, e.line, "the " + e.name + " element has no vertex_indices list");
    }
    return out;
}

}  // namespace meshdiff::ply::detail

// SPDX-License-Identifier: MIT
// What each property of the vertex, face and tristrips elements means (internal to reader.ply).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ply_header.h"

namespace meshdiff::ply::detail {

// X ... Alpha are also the index into the per-vertex value array of read_vertices.
enum class Role : std::uint8_t {
    X,
    Y,
    Z,
    Nx,
    Ny,
    Nz,
    Red,
    Green,
    Blue,
    Alpha,
    Field,
    Indices,
    Skip
};

struct Slot
{
    Role role = Role::Skip;
    Type type = Type::Float32;
    bool list = false;
    Type count_type = Type::UInt8;
    double scale = 1;       //!< colour channels: 1/255, 1/65535 or 1
    std::size_t field = 0;  //!< Role::Field: index into the element's field list
    std::string what;       //!< "vertex property 'x'", for messages
};

struct Layout
{
    std::vector<Slot> slots;
    std::vector<std::string> fields;
    bool normals = false;
    bool colors = false;
};

//! The slot of property p of element e, with its message name ("vertex property 'x'").
Slot make_slot(const Element& e, const Property& p, Role role);
//! The meaning of a vertex property name (x, nx, red, diffuse_red, ...), none for a field.
std::optional<Role> vertex_role(std::string_view name);
//! The slots of the vertex element. \throw IOError when x, y or z is missing or a list.
Layout vertex_layout(const Element& e, const std::string& source);
//! face and tristrips: the index list, plus (faces only) scalar fields.
Layout index_layout(const Element& e, const std::string& source, bool with_fields);

}  // namespace meshdiff::ply::detail

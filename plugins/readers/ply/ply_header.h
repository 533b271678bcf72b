// SPDX-License-Identifier: MIT
// The PLY header: element and property declarations, the scalar types and the header parser
// (internal to reader.ply).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/text_scanner.h"

namespace meshdiff::ply::detail {

enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

constexpr std::size_t size_of(Type t)
{
    constexpr std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[static_cast<int>(t)];
}

//! Calls f with a value of the C++ type that `t` names (the one switch over the PLY types).
template <class F>
auto with_type(Type t, F&& f)
{
    switch (t) {
        case Type::Int8:
            return f(std::int8_t{});
        case Type::UInt8:
            return f(std::uint8_t{});
        case Type::Int16:
            return f(std::int16_t{});
        case Type::UInt16:
            return f(std::uint16_t{});
        case Type::Int32:
            return f(std::int32_t{});
        case Type::UInt32:
            return f(std::uint32_t{});
        case Type::Float32:
            return f(float{});
        case Type::Float64:
            break;
    }
    return f(double{});
}

constexpr bool is_integer(Type t)
{
    return t != Type::Float32 && t != Type::Float64;
}

struct Property
{
    std::string name;
    Type type = Type::Float32;  //!< the value type; for a list, the type of its entries
    bool list = false;
    Type count_type = Type::UInt8;
};

struct Element
{
    std::string name;
    std::uint64_t count = 0;
    std::size_t line = 0;  //!< header line, for messages about the element as a whole
    std::vector<Property> props;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Header
{
    Format format = Format::Ascii;
    std::vector<Element> elements;
    std::size_t end_line = 0;  //!< the line of end_header
};

//! Throws IOError "SOURCE:LINE: message".
[[noreturn]] void fail_at(const std::string& source, std::size_t line, std::string_view message);
//! Throws InvalidInputError "SOURCE:LINE: message".
[[noreturn]] void invalid_at(const std::string& source, std::size_t line, std::string_view message);

//! Reads the header up to and including the end_header line; `in` is left on the body.
//! \throw IOError "SOURCE:LINE: what" for a malformed header.
Header parse_header(TextScanner& in);

}  // namespace meshdiff::ply::detail

// SPDX-License-Identifier: MIT
#include "ply_header.h"

#include <cctype>
#include <optional>

#include "meshdiff/errors.h"
#include "meshdiff/warnings.h"

namespace meshdiff::ply::detail {
namespace {

std::optional<Type> parse_type(std::string_view word)
{
    struct Name
    {
        std::string_view name;
        Type type;
    };
    // Both the original names (PLY 1.0 paper) and the sized ones (rply, VTK, Blender).
    static constexpr Name names[] = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    for (const Name& n : names) {
        if (n.name == word) {
            return n.type;
        }
    }
    return std::nullopt;
}

// A header line for a message: printable, at most 40 bytes (a binary file without end_header
// would otherwise put its garbage into the message).
std::string quoted(std::string_view text, std::size_t limit = 40)
{
    std::string s = "'";
    for (char c : text.substr(0, limit)) {
        const auto u = static_cast<unsigned char>(c);
        s += (u < 32 || u > 126) ? '?' : c;
    }
    return s + (text.size() > limit ? "...'" : "'");
}

std::vector<std::string_view> split_words(std::string_view line)
{
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) {
            ++i;
        }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') {
            ++i;
        }
        if (i > start) {
            words.push_back(line.substr(start, i - start));
        }
    }
    return words;
}

}  // namespace

[[noreturn]] void fail_at(const std::string& source, std::size_t line, std::string_view message)
{
    throw IOError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

[[noreturn]] void invalid_at(const std::string& source, std::size_t line, std::string_view message)
{
    throw InvalidInputError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

Header parse_header(TextScanner& in)
{
    const std::string& src = in.source();
    if (in.remaining() == 0) {
        fail_at(src, 1, "empty file; a PLY file starts with the line 'ply'");
    }
    const std::vector<std::string_view> magic = split_words(in.line_rest());
    if (magic.size() != 1 || magic[0] != "ply") {
        fail_at(src, 1, "not a PLY file: the first line must be 'ply'");
    }
    Header h;
    bool have_format = false;
    std::size_t unknown_lines = 0, first_unknown_line = 0;
    std::string_view first_unknown;
    while (true) {
        if (in.remaining() == 0) {
            fail_at(src, in.line(), "the header has no end_header line");
        }
        const std::size_t line = in.line();
        const std::string_view text = in.line_rest();
        const std::vector<std::string_view> w = split_words(text);
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") {
            continue;
        }
        if (w[0] == "end_header") {
            h.end_line = line;
            break;
        }
        const bool starts_with_number = std::isdigit(static_cast<unsigned char>(w[0][0])) ||
                                        w[0][0] == '-' || w[0][0] == '+' || w[0][0] == '.';
        if (w[0] == "format") {
            if (have_format) {
                fail_at(src, line, "a second format line");
            }
            if (w.size() != 3) {
                fail_at(src, line, "expected 'format ENCODING 1.0', found " + quoted(text));
            }
            if (w[1] == "ascii") {
                h.format = Format::Ascii;
            } else if (w[1] == "binary_little_endian") {
                h.format = Format::BinaryLittle;
            } else if (w[1] == "binary_big_endian") {
                h.format = Format::BinaryBig;
            } else {
                fail_at(src, line,
                        "unknown encoding " + quoted(w[1]) +
                            " (ascii, binary_little_endian or binary_big_endian)");
            }
            have_format = true;
        } else if (w[0] == "element") {
            std::int64_t count = 0;
            if (w.size() != 3 || !parse_int(w[2], count) || count < 0) {
                fail_at(src, line,
                        "expected 'element NAME COUNT' with a count of 0 or more, "
                        "found " +
                            quoted(text));
            }
            // Two vertex or face elements would make indices ambiguous; other elements may
            // repeat, each is read (tristrips) or skipped on its own.
            for (const Element& e : h.elements) {
                if (e.name == w[1] && (e.name == "vertex" || e.name == "face")) {
                    fail_at(src, line, "a second '" + std::string(w[1]) + "' element");
                }
            }
            h.elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(count), line, {}});
        } else if (w[0] == "property") {
            if (h.elements.empty()) {
                fail_at(src, line, "a property before any element");
            }
            Property p;
            if (w.size() >= 2 && w[1] == "list") {
                const auto count_type = w.size() == 5 ? parse_type(w[2]) : std::nullopt;
                const auto type = w.size() == 5 ? parse_type(w[3]) : std::nullopt;
                if (!count_type || !type) {
                    fail_at(src, line,
                            "expected 'property list COUNT_TYPE TYPE NAME' with PLY "
                            "types, found " +
                                quoted(text));
                }
                if (!is_integer(*count_type)) {
                    fail_at(src, line, "the count type of a list must be an integer type");
                }
                p = {std::string(w[4]), *type, true, *count_type};
            } else {
                const auto type = w.size() == 3 ? parse_type(w[1]) : std::nullopt;
                if (!type) {
                    fail_at(src, line,
                            "expected 'property TYPE NAME' with a PLY type, found " + quoted(text));
                }
                p = {std::string(w[2]), *type, false, Type::UInt8};
            }
            h.elements.back().props.push_back(std::move(p));
        } else if (starts_with_number) {
            // Numbers are data: end_header is missing.
            fail_at(src, line,
                    "not a PLY header line: " + quoted(text) +
                        (have_format ? " (is end_header missing?)" : ""));
        } else {
            // A line of words that is not PLY, such as Blender 2.47's bare "Created by
            // Blender3D 247 - www.blender.org, source file: ...": other tools skip it, and so do
            // we, with one warning once the header turned out well-formed.
            if (unknown_lines++ == 0) {
                first_unknown_line = line;
                first_unknown = text;
            }
        }
    }
    if (unknown_lines > 0) {
        warn(src + ":" + std::to_string(first_unknown_line) + ": ignored " +
             (unknown_lines == 1
                  ? std::string("a header line that is not PLY: ")
                  : std::to_string(unknown_lines) + " header lines that are not PLY, the first: ") +
             quoted(first_unknown, 200));
    }
    if (!have_format) {
        fail_at(src, h.end_line, "the header has no format line");
    }
    return h;
}

}  // namespace meshdiff::ply::detail

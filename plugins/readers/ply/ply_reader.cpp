// SPDX-License-Identifier: MIT
#include "ply_reader.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "meshdiff/byte_reader.h"
#include "meshdiff/errors.h"
#include "meshdiff/parallel.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff::ply {
namespace {

// ---------------------------------------------------------------------------------------------
// Header model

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

[[noreturn]] void fail_at(const std::string& source, std::size_t line, std::string_view message)
{
    throw IOError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

[[noreturn]] void invalid_at(const std::string& source, std::size_t line, std::string_view message)
{
    throw InvalidInputError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

// A header line for a message: printable, at most 40 bytes (a binary file without end_header
// would otherwise put its garbage into the message).
std::string quoted(std::string_view text)
{
    std::string s = "'";
    for (char c : text.substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        s += (u < 32 || u > 126) ? '?' : c;
    }
    return s + (text.size() > 40 ? "...'" : "'");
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

//! Reads the header up to and including the end_header line; `in` is left on the body.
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
        } else {
            fail_at(src, line,
                    "not a PLY header line: " + quoted(text) +
                        (have_format ? " (is end_header missing?)" : ""));
        }
    }
    if (!have_format) {
        fail_at(src, h.end_line, "the header has no format line");
    }
    return h;
}

// ---------------------------------------------------------------------------------------------
// Value sources: the same element loops run over ascii text and binary bytes.

//! Ascii body: one record per line, values separated by blanks.
class AsciiSource
{
public:
    explicit AsciiSource(TextScanner& in) : in_(in) {}

    void start(const Element& e, std::uint64_t index)
    {
        element_ = &e;
        index_ = index;
        if (in_.at_end()) {
            fail("the file is truncated: it ends after " + std::to_string(index) + " of " +
                 std::to_string(e.count) + " " + e.name + " records");
        }
    }
    double scalar(Type t, std::string_view what)
    {
        on_line(what);
        const double v = in_.number(what);
        // The declared type rules, as in binary: "0.850855" of a float property is the float
        // nearest to it, so ascii and binary copies of a file give the same mesh.
        return t == Type::Float32 ? static_cast<double>(static_cast<float>(v)) : v;
    }
    std::int64_t integer(Type, std::string_view what)
    {
        on_line(what);
        return in_.integer(what);
    }
    void skip(Type, std::string_view what)
    {
        on_line(what);
        in_.token();
    }
    void check_list(std::int64_t n, Type)
    {
        if (n < 0) {
            fail("negative list count " + std::to_string(n));
        }
        // Each entry takes at least one byte.
        if (static_cast<std::uint64_t>(n) > in_.remaining()) {
            fail("a list of " + std::to_string(n) +
                 " entries is longer than the rest of the file (truncated or corrupt)");
        }
    }
    void finish()
    {
        if (!in_.at_line_end()) {
            // Usually a header count that is smaller than the data, or a missing property.
            fail("more values on the line than the " + std::to_string(element_->props.size()) +
                 " properties of a " + element_->name + " record");
        }
    }
    std::size_t remaining() const { return in_.remaining(); }
    double fraction() const
    {
        return static_cast<double>(in_.offset()) /
               static_cast<double>(in_.offset() + in_.remaining() + 1);
    }
    //! Bytes a record of `e` takes at least, for reserving: a digit and a blank per value.
    static std::size_t min_record_bytes(const Element& e) { return 2 * e.props.size(); }
    static std::size_t min_entry_bytes(Type) { return 2; }

    [[noreturn]] void fail(std::string_view message) const
    {
        in_.fail(label() + std::string(message));
    }
    [[noreturn]] void invalid(std::string_view message) const
    {
        in_.invalid(label() + std::string(message));
    }

private:
    std::string label() const { return element_->name + " " + std::to_string(index_) + ": "; }
    void on_line(std::string_view what)
    {
        if (in_.at_line_end()) {
            if (in_.remaining() == 0) {
                fail("the file is truncated before " + std::string(what));
            }
            fail("the line ends before " + std::string(what));
        }
    }

    TextScanner& in_;
    const Element* element_ = nullptr;
    std::uint64_t index_ = 0;
};

//! Binary body in one byte order. Every read is bounds-checked by ByteReader; the check in
//! get() comes first so that a short file reports its element, not only its byte.
template <bool Little>
class BinarySource
{
public:
    BinarySource(std::string_view bytes, std::size_t body_offset, const std::string& source)
        : in_(bytes, source), size_(bytes.size())
    {
        in_.skip(body_offset, "the PLY header");
    }

    void start(const Element& e, std::uint64_t index)
    {
        element_ = &e;
        index_ = index;
        start_ = in_.offset();
    }
    double scalar(Type t, std::string_view)
    {
        return with_type(t, [&](auto v) { return static_cast<double>(get<decltype(v)>()); });
    }
    std::int64_t integer(Type t, std::string_view what)
    {
        if (t == Type::Float32 || t == Type::Float64) {
            // The header parser only lets integer types reach here; keep a float out of UB anyway.
            const double v = scalar(t, what);
            if (!(std::abs(v) < 9.0e18)) {
                fail(std::string(what) + " is not a usable integer");
            }
            return static_cast<std::int64_t>(v);
        }
        return with_type(t, [&](auto v) { return static_cast<std::int64_t>(get<decltype(v)>()); });
    }
    void skip(Type t, std::string_view)
    {
        if (in_.remaining() < size_of(t)) {
            truncated();
        }
        in_.skip(size_of(t), "a PLY value");
    }
    void check_list(std::int64_t n, Type entry)
    {
        if (n < 0) {
            fail("negative list count " + std::to_string(n));
        }
        if (static_cast<std::uint64_t>(n) > in_.remaining() / size_of(entry)) {
            fail("a list of " + std::to_string(n) + " entries needs " +
                 std::to_string(static_cast<std::uint64_t>(n)) + " x " +
                 std::to_string(size_of(entry)) + " bytes, but only " +
                 std::to_string(in_.remaining()) + " remain (truncated or corrupt file)");
        }
    }
    void finish() {}
    std::size_t remaining() const { return in_.remaining(); }
    double fraction() const
    {
        return static_cast<double>(in_.offset()) / static_cast<double>(size_ + 1);
    }
    //! The unread bytes, for the fixed-layout fast paths; advance() consumes them.
    const char* raw() const { return in_.data() + in_.offset(); }
    void advance(std::size_t n) { in_.skip(n, "a PLY record"); }
    static constexpr bool little = Little;
    static std::size_t min_record_bytes(const Element& e)
    {
        std::size_t n = 0;
        for (const Property& p : e.props) {
            n += size_of(p.list ? p.count_type : p.type);
        }
        return n;
    }
    static std::size_t min_entry_bytes(Type t) { return size_of(t); }

    [[noreturn]] void fail(std::string_view message) const
    {
        throw IOError(label() + std::string(message));
    }
    [[noreturn]] void invalid(std::string_view message) const
    {
        throw InvalidInputError(label() + std::string(message));
    }

private:
    template <class T>
    T get()
    {
        if (in_.remaining() < sizeof(T)) {
            truncated();
        }
        return in_.read<T>(Little, "a PLY value");
    }
    [[noreturn]] void truncated() const
    {
        fail("the file is truncated: it ends at byte " + std::to_string(size_) + " inside " +
             element_->name + " " + std::to_string(index_) + " of " +
             std::to_string(element_->count));
    }
    std::string label() const
    {
        return in_.source() + ": " + element_->name + " " + std::to_string(index_) + " (byte " +
               std::to_string(start_) + "): ";
    }

    ByteReader in_;
    std::size_t size_;
    const Element* element_ = nullptr;
    std::uint64_t index_ = 0;
    std::size_t start_ = 0;
};

// ---------------------------------------------------------------------------------------------
// What each property of a known element means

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

//! face and tristrips: the index list, plus (faces only) scalar fields.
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

// ---------------------------------------------------------------------------------------------
// The element loops

constexpr std::uint64_t progress_every = 1u << 16;

struct Builder
{
    TriangleMesh mesh;
    std::uint64_t vertex_count = 0;  //!< from the header: indices are checked against it
    std::vector<std::vector<double>> vertex_values;
    std::vector<std::vector<double>> face_values;
    std::size_t polygons = 0;
    std::size_t strip_triangles = 0;
    bool any_polygon = false;
    int threads = 1;  //!< for the fixed-layout fast paths (ReadInput::threads)
};

//! Records the fixed-layout paths decode between two progress reports, in parallel where
//! ReadInput::threads allows (1/4 of a 1M-face file).
constexpr std::uint64_t decode_block = 1u << 18;

//! \brief Calls step(i) for the records i of [begin, end) on `threads` threads, each thread
//! stopping at its first record whose step returns false. \return the lowest such record (end
//! when there is none): every record before it was stepped, at any split, so it is the one a
//! serial loop would stop at.
template <class Step>
std::uint64_t first_failing(std::uint64_t begin, std::uint64_t end, int threads, const Step& step)
{
    std::atomic<std::uint64_t> first{end};
    parallel_for(
        end - begin, threads,
        [&](std::size_t lo, std::size_t hi) {
            for (std::uint64_t i = begin + lo; i < begin + hi; ++i) {
                if (!step(i)) {
                    std::uint64_t seen = first.load();
                    while (i < seen && !first.compare_exchange_weak(seen, i)) {
                    }
                    return;
                }
            }
        },
        4096);
    return first;
}

template <class Source>
void skip_list(Source& in, const Slot& s)
{
    const std::int64_t n = in.integer(s.count_type, s.what);
    in.check_list(n, s.type);
    for (std::int64_t k = 0; k < n; ++k) {
        in.skip(s.type, s.what);
    }
}

//! A value of type T stored in `little` byte order at p.
template <class T>
T load(const char* p, bool little)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (little != (std::endian::native == std::endian::little)) {
        std::reverse(b, b + sizeof(T));
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

//! \brief The common binary vertex record, read without the per-property dispatch: scalars
//! only, x, y and z float or double, nothing else kept (no normals, colours or fields), so
//! every record has the same size and the coordinates fixed offsets. A 1M-face file loads
//! ~10x faster. \return false (nothing read) when the layout does not fit or the bytes are
//! too few; the general loop then reads the element and reports where it ends.
template <class Source>
bool read_vertices_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                         Progress& progress)
{
    if (layout.normals || layout.colors || !layout.fields.empty()) {
        return false;
    }
    std::size_t stride = 0, offset[3] = {0, 0, 0};
    bool is_double[3] = {false, false, false};
    for (const Slot& s : layout.slots) {
        if (s.list) {
            return false;
        }
        if (s.role <= Role::Z) {
            if (s.type != Type::Float32 && s.type != Type::Float64) {
                return false;
            }
            offset[static_cast<int>(s.role)] = stride;
            is_double[static_cast<int>(s.role)] = s.type == Type::Float64;
        }
        stride += size_of(s.type);
    }
    if (stride == 0 || e.count > in.remaining() / stride) {
        return false;
    }
    auto& positions = b.mesh.positions;
    positions.resize(e.count);
    const char* base = in.raw();
    auto decode = [&](std::uint64_t v) {
        const char* rec = base + v * stride;
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            p[k] = is_double[k] ? load<double>(rec + offset[k], Source::little)
                                : static_cast<double>(load<float>(rec + offset[k], Source::little));
        }
        return p;
    };
    std::uint64_t start = 0;  // the first record of the block; `in` stands there
    auto refuse = [&](std::uint64_t v, const Vec3& p) {
        in.advance((v - start) * stride);
        in.start(e, v);
        in.invalid("non-finite coordinate (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                   ", " + std::to_string(p.z) + ")");
    };
    // Blocks of records, progress between them; inside a block each record on its own, on
    // b.threads threads: any split gives the same positions, and the first non-finite vertex
    // (the lowest index any thread saw) is the one reported.
    for (; start < e.count; start += decode_block) {
        progress.check(in.fraction(), "reading PLY");
        const std::uint64_t end = std::min(e.count, start + decode_block);
        const std::uint64_t bad = first_failing(start, end, b.threads, [&](std::uint64_t v) {
            positions[v] = decode(v);
            return is_finite(positions[v]);
        });
        if (bad < end) {
            refuse(bad, positions[bad]);
        }
        in.advance((end - start) * stride);
    }
    return true;
}

//! \brief Triangles of the common binary face element (one index list with an 8-bit count and
//! 32-bit indices, nothing else), read without the per-property dispatch for as long as the
//! records are triangles. \return the records read; the general loop goes on from there.
template <class Source>
std::uint64_t read_triangles_fixed(Source& in, const Element& e, const Layout& layout, Builder& b,
                                   Progress& progress)
{
    if (layout.slots.size() != 1 || layout.slots[0].role != Role::Indices) {
        return 0;
    }
    const Slot& s = layout.slots[0];
    if (size_of(s.count_type) != 1 || size_of(s.type) != 4) {
        return 0;
    }
    const bool is_signed = s.type == Type::Int32;
    constexpr std::size_t record = 13;
    auto& faces = b.mesh.faces;
    const std::uint64_t most = std::min<std::uint64_t>(e.count, in.remaining() / record);
    const char* base = in.raw();
    auto is_triangle = [&](std::uint64_t f) {
        return static_cast<unsigned char>(base[f * record]) == 3;
    };
    auto index = [&](std::uint64_t f, int k) {
        const char* q = base + f * record + 1 + 4 * k;
        return is_signed ? static_cast<std::int64_t>(load<std::int32_t>(q, Source::little))
                         : static_cast<std::int64_t>(load<std::uint32_t>(q, Source::little));
    };
    auto valid = [&](std::int64_t i) {
        return i >= 0 && static_cast<std::uint64_t>(i) < b.vertex_count;
    };
    std::uint64_t n = 0;  // records read; `in` stands at record n
    // The first corner of face f that is out of range, reported at its face.
    auto refuse = [&](std::uint64_t f) {
        int k = 0;
        while (k < 2 && valid(index(f, k))) {
            ++k;
        }
        in.advance(static_cast<std::size_t>((f - n) * record));
        in.start(e, f);
        in.invalid("uses vertex " + std::to_string(index(f, k)) + ", but there are " +
                   std::to_string(b.vertex_count) + " vertices");
    };
    const std::size_t first = faces.size();
    // Blocks of records, progress between them; inside a block each face on its own, on
    // b.threads threads. The lowest record that is not a triangle with good indices is where a
    // serial loop stops: a bad index is reported there, another record ends the run (the
    // general loop goes on from it). The same at any split.
    faces.resize(first + most);
    while (n < most) {
        progress.check(in.fraction(), "reading PLY");
        const std::uint64_t start = n, end = std::min(most, start + decode_block);
        const std::uint64_t stop = first_failing(start, end, b.threads, [&](std::uint64_t f) {
            if (!is_triangle(f)) {
                return false;
            }
            Face& t = faces[first + f];
            for (int k = 0; k < 3; ++k) {
                const std::int64_t i = index(f, k);
                if (!valid(i)) {
                    return false;
                }
                t[k] = static_cast<std::uint32_t>(i);
            }
            return true;
        });
        if (stop < end && is_triangle(stop)) {
            refuse(stop);
        }
        in.advance(static_cast<std::size_t>((stop - start) * record));
        n = stop;
        if (stop < end) {
            break;
        }
    }
    faces.resize(first + n);
    b.polygons += n;
    return n;
}

template <class Source>
void read_vertices(Source& in, const Element& e, const Layout& layout, Builder& b,
                   Progress& progress)
{
    if constexpr (requires { Source::little; }) {
        if (read_vertices_fixed(in, e, layout, b, progress)) {
            return;
        }
    }
    const std::size_t reserve = safe_reserve(
        e.count, std::max<std::size_t>(1, Source::min_record_bytes(e)), in.remaining());
    TriangleMesh& mesh = b.mesh;
    mesh.positions.reserve(reserve);
    if (layout.normals) {
        mesh.normals.reserve(reserve);
    }
    if (layout.colors) {
        mesh.colors.reserve(reserve);
    }
    b.vertex_values.assign(layout.fields.size(), {});
    for (auto& values : b.vertex_values) {
        values.reserve(reserve);
    }
    for (std::uint64_t v = 0; v < e.count; ++v) {
        if (v % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, v);
        double val[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
        for (const Slot& s : layout.slots) {
            switch (s.role) {
                case Role::Field:
                    b.vertex_values[s.field].push_back(in.scalar(s.type, s.what));
                    break;
                case Role::Skip:
                    if (s.list) {
                        skip_list(in, s);
                    } else {
                        in.skip(s.type, s.what);
                    }
                    break;
                default:
                    val[static_cast<int>(s.role)] = in.scalar(s.type, s.what) * s.scale;
                    break;
            }
        }
        in.finish();
        const Vec3 p{val[0], val[1], val[2]};
        if (!is_finite(p)) {
            in.invalid("non-finite coordinate (" + std::to_string(p.x) + ", " +
                       std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
        }
        mesh.positions.push_back(p);
        if (layout.normals) {
            mesh.normals.push_back({val[3], val[4], val[5]});
        }
        if (layout.colors) {
            auto channel = [&](int i) {
                return std::min(1.f, std::max(0.f, static_cast<float>(val[i])));
            };
            mesh.colors.push_back({channel(6), channel(7), channel(8), channel(9)});
        }
    }
}

template <class Source>
void read_faces(Source& in, const Element& e, const Layout& layout, Builder& b, Progress& progress)
{
    // A valid face holds at least three corners.
    std::size_t min_bytes = Source::min_record_bytes(e);
    for (const Slot& s : layout.slots) {
        if (s.role == Role::Indices) {
            min_bytes += 3 * Source::min_entry_bytes(s.type);
        }
    }
    const std::size_t reserve = safe_reserve(e.count, min_bytes, in.remaining());
    TriangleMesh& mesh = b.mesh;
    mesh.faces.reserve(mesh.faces.size() + reserve);
    for (auto& values : b.face_values) {
        values.reserve(values.size() + reserve);
    }
    std::uint64_t first = 0;
    if constexpr (requires { Source::little; }) {
        first = read_triangles_fixed(in, e, layout, b, progress);
    }
    std::vector<std::uint32_t> poly;
    std::vector<double> field(layout.fields.size());
    for (std::uint64_t f = first; f < e.count; ++f) {
        if (f % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, f);
        poly.clear();
        for (const Slot& s : layout.slots) {
            if (s.role == Role::Indices) {
                const std::int64_t n = in.integer(s.count_type, s.what);
                in.check_list(n, s.type);
                if (n < 3) {
                    in.invalid("a face with " + std::to_string(n) +
                               " corners; a face needs at least 3");
                }
                for (std::int64_t k = 0; k < n; ++k) {
                    const std::int64_t i = in.integer(s.type, s.what);
                    if (i < 0 || static_cast<std::uint64_t>(i) >= b.vertex_count) {
                        in.invalid("uses vertex " + std::to_string(i) + ", but there are " +
                                   std::to_string(b.vertex_count) + " vertices");
                    }
                    poly.push_back(static_cast<std::uint32_t>(i));
                }
            } else if (s.role == Role::Field) {
                field[s.field] = in.scalar(s.type, s.what);
            } else if (s.list) {
                skip_list(in, s);
            } else {
                in.skip(s.type, s.what);
            }
        }
        in.finish();
        ++b.polygons;
        b.any_polygon = b.any_polygon || poly.size() > 3;
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
            mesh.faces.push_back({poly[0], poly[k], poly[k + 1]});
            for (std::size_t j = 0; j < field.size(); ++j) {
                b.face_values[j].push_back(field[j]);
            }
        }
    }
}

template <class Source>
void read_strips(Source& in, const Element& e, const Layout& layout, Builder& b, Progress& progress)
{
    TriangleMesh& mesh = b.mesh;
    constexpr double no_value = std::numeric_limits<double>::quiet_NaN();
    for (std::uint64_t r = 0; r < e.count; ++r) {
        if (r % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, r);
        for (const Slot& s : layout.slots) {
            if (s.role != Role::Indices) {
                if (s.list) {
                    skip_list(in, s);
                } else {
                    in.skip(s.type, s.what);
                }
                continue;
            }
            const std::int64_t n = in.integer(s.count_type, s.what);
            in.check_list(n, s.type);
            mesh.faces.reserve(mesh.faces.size() + static_cast<std::size_t>(n));
            // Triangle t of a strip is (s[t], s[t+1], s[t+2]), with the first two swapped on odd
            // t so that every triangle keeps the winding of the first. Joined strips repeat an
            // index to flip parity; those zero-area joints are not triangles of the surface.
            std::uint32_t a = 0, c = 0;
            std::uint64_t in_strip = 0;
            for (std::int64_t k = 0; k < n; ++k) {
                std::int64_t i = in.integer(s.type, s.what);
                if (s.type == Type::UInt32 && i == std::numeric_limits<std::uint32_t>::max()) {
                    i = -1;  // -1 written through an unsigned type
                }
                if (i == -1) {
                    in_strip = 0;
                    continue;
                }
                if (i < 0 || static_cast<std::uint64_t>(i) >= b.vertex_count) {
                    in.invalid("uses vertex " + std::to_string(i) + ", but there are " +
                               std::to_string(b.vertex_count) + " vertices");
                }
                const auto v = static_cast<std::uint32_t>(i);
                if (in_strip >= 2 && a != c && c != v && a != v) {
                    mesh.faces.push_back(in_strip % 2 == 0 ? Face{a, c, v} : Face{c, a, v});
                    for (auto& values : b.face_values) {
                        values.push_back(no_value);
                    }
                    ++b.strip_triangles;
                }
                a = c;
                c = v;
                ++in_strip;
            }
        }
        in.finish();
    }
}

template <class Source>
void skip_element(Source& in, const Element& e, Progress& progress)
{
    // An element without properties takes no bytes, however many records it claims.
    if (e.props.empty()) {
        return;
    }
    Layout layout;
    for (const Property& p : e.props) {
        layout.slots.push_back(make_slot(e, p, Role::Skip));
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
        if (r % progress_every == 0) {
            progress.check(in.fraction(), "reading PLY");
        }
        in.start(e, r);
        for (const Slot& s : layout.slots) {
            if (s.list) {
                skip_list(in, s);
            } else {
                in.skip(s.type, s.what);
            }
        }
        in.finish();
    }
}

template <class Source>
TriangleMesh read_body(Source& in, const Header& h, const std::string& source, Progress& progress,
                       int threads)
{
    Builder b;
    b.threads = threads;
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    for (const Element& e : h.elements) {
        if (e.name == "vertex") {
            vertex = &e;
        } else if (e.name == "face") {
            face = &e;
        }
    }
    if (!vertex) {
        fail_at(source, h.end_line, "the header declares no vertex element");
    }
    if (vertex->count > std::numeric_limits<std::uint32_t>::max()) {
        fail_at(source, vertex->line,
                std::to_string(vertex->count) + " vertices: more than 32-bit indices can address");
    }
    b.vertex_count = vertex->count;
    const Layout vertex_fields = vertex_layout(*vertex, source);
    Layout face_fields;
    if (face) {
        face_fields = index_layout(*face, source, true);
        // Created before any element is read, so that strip triangles read first get NaN too.
        b.face_values.assign(face_fields.fields.size(), {});
    }
    for (const Element& e : h.elements) {
        if (&e == vertex) {
            read_vertices(in, e, vertex_fields, b, progress);
        } else if (&e == face) {
            read_faces(in, e, face_fields, b, progress);
        } else if (e.name == "tristrips") {
            read_strips(in, e, index_layout(e, source, false), b, progress);
        } else {
            skip_element(in, e, progress);
        }
    }
    TriangleMesh& mesh = b.mesh;
    if (mesh.faces.empty()) {
        const bool strips = std::any_of(h.elements.begin(), h.elements.end(),
                                        [](const Element& e) { return e.name == "tristrips"; });
        invalid_at(source, face ? face->line : h.end_line,
                   face || strips ? "the file has no triangles"
                                  : "the file has no faces (no face or tristrips element)");
    }
    if (b.any_polygon) {
        mesh.source_polygons = b.polygons + b.strip_triangles;
    }
    for (std::size_t i = 0; i < vertex_fields.fields.size(); ++i) {
        mesh.set_vertex_field(vertex_fields.fields[i], std::move(b.vertex_values[i]));
    }
    for (std::size_t i = 0; i < face_fields.fields.size(); ++i) {
        mesh.set_face_field(face_fields.fields[i], std::move(b.face_values[i]));
    }
    return std::move(b.mesh);
}

// ---------------------------------------------------------------------------------------------
// Writer helpers

//! A property name the reader reads back as the same field: a PLY word, no reserved meaning,
//! not used before in the same element.
std::string property_name(std::string_view name, std::vector<std::string>& used, bool vertex)
{
    std::string word;
    for (char c : name) {
        const auto u = static_cast<unsigned char>(c);
        word += (u <= 32 || u > 126) ? '_' : c;
    }
    if (word.empty()) {
        word = "field";
    }
    auto taken = [&](const std::string& w) {
        const bool reserved =
            vertex ? vertex_role(w).has_value() : (w == "vertex_indices" || w == "vertex_index");
        return reserved || std::find(used.begin(), used.end(), w) != used.end();
    };
    std::string out = word;
    for (int k = 2; taken(out); ++k) {
        out = word + "_" + std::to_string(k);
    }
    used.push_back(out);
    return out;
}

std::uint8_t to_byte(float c)
{
    const float v = std::round(std::min(1.f, std::max(0.f, c)) * 255.f);
    return static_cast<std::uint8_t>(v);
}

//! Stores `v` little endian at `p` and advances it.
template <class T>
void put(char*& p, T v)
{
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
        std::reverse(b, b + sizeof(T));
    }
    std::memcpy(p, b, sizeof(T));
    p += sizeof(T);
}

template <class T>
void append_number(std::string& out, T v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

}  // namespace

TriangleMesh read_ply(const ReadInput& input, Progress& progress)
{
    TextScanner in(input.bytes, input.source);
    const Header h = parse_header(in);
    switch (h.format) {
        case Format::Ascii: {
            AsciiSource src(in);
            return read_body(src, h, input.source, progress, input.threads);
        }
        case Format::BinaryLittle: {
            BinarySource<true> src(input.bytes, in.offset(), input.source);
            return read_body(src, h, input.source, progress, input.threads);
        }
        case Format::BinaryBig: {
            BinarySource<false> src(input.bytes, in.offset(), input.source);
            return read_body(src, h, input.source, progress, input.threads);
        }
    }
    return {};
}

std::string write_ply(const TriangleMesh& mesh, bool binary)
{
    const std::size_t nv = mesh.n_vertices();
    const std::size_t nf = mesh.n_faces();
    if (nv > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        throw InvalidInputError("PLY writer: " + std::to_string(nv) +
                                " vertices are more than a PLY int index can address");
    }
    const bool normals = !mesh.normals.empty();
    const bool colors = !mesh.colors.empty();

    std::string out = "ply\nformat ";
    out += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
    out += "comment written by meshdiff\n";
    out += "element vertex " + std::to_string(nv) + "\n";
    out += "property double x\nproperty double y\nproperty double z\n";
    if (normals) {
        out += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    if (colors) {
        out +=
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "property uchar alpha\n";
    }
    std::vector<std::string> used;
    for (const NamedField& f : mesh.vertex_fields) {
        out += "property float " + property_name(f.name, used, true) + "\n";
    }
    out += "element face " + std::to_string(nf) + "\n";
    out += "property list uchar int vertex_indices\n";
    used.clear();
    for (const NamedField& f : mesh.face_fields) {
        out += "property float " + property_name(f.name, used, false) + "\n";
    }
    out += "end_header\n";

    if (binary) {
        const std::size_t vertex_bytes =
            24 + (normals ? 12 : 0) + (colors ? 4 : 0) + 4 * mesh.vertex_fields.size();
        const std::size_t face_bytes = 13 + 4 * mesh.face_fields.size();
        const std::size_t header = out.size();
        out.resize(header + nv * vertex_bytes + nf * face_bytes);
        char* p = out.data() + header;
        for (std::size_t v = 0; v < nv; ++v) {
            const Vec3& x = mesh.positions[v];
            put(p, x.x);
            put(p, x.y);
            put(p, x.z);
            if (normals) {
                const Vec3& n = mesh.normals[v];
                put(p, static_cast<float>(n.x));
                put(p, static_cast<float>(n.y));
                put(p, static_cast<float>(n.z));
            }
            if (colors) {
                const Rgba& c = mesh.colors[v];
                put(p, to_byte(c.r));
                put(p, to_byte(c.g));
                put(p, to_byte(c.b));
                put(p, to_byte(c.a));
            }
            for (const NamedField& f : mesh.vertex_fields) {
                put(p, static_cast<float>(f.values[v]));
            }
        }
        for (std::size_t i = 0; i < nf; ++i) {
            const Face& f = mesh.faces[i];
            put(p, std::uint8_t{3});
            put(p, static_cast<std::int32_t>(f[0]));
            put(p, static_cast<std::int32_t>(f[1]));
            put(p, static_cast<std::int32_t>(f[2]));
            for (const NamedField& field : mesh.face_fields) {
                put(p, static_cast<float>(field.values[i]));
            }
        }
        return out;
    }

    out.reserve(out.size() + nv * (64 + 12 * mesh.vertex_fields.size()) + nf * 24);
    for (std::size_t v = 0; v < nv; ++v) {
        const Vec3& x = mesh.positions[v];
        append_number(out, x.x);
        out += ' ';
        append_number(out, x.y);
        out += ' ';
        append_number(out, x.z);
        if (normals) {
            const Vec3& n = mesh.normals[v];
            for (double c : {n.x, n.y, n.z}) {
                out += ' ';
                append_number(out, static_cast<float>(c));
            }
        }
        if (colors) {
            const Rgba& c = mesh.colors[v];
            for (float ch : {c.r, c.g, c.b, c.a}) {
                out += ' ';
                append_number(out, static_cast<unsigned>(to_byte(ch)));
            }
        }
        for (const NamedField& f : mesh.vertex_fields) {
            out += ' ';
            append_number(out, static_cast<float>(f.values[v]));
        }
        out += '\n';
    }
    for (std::size_t i = 0; i < nf; ++i) {
        const Face& f = mesh.faces[i];
        out += '3';
        for (std::uint32_t c : f) {
            out += ' ';
            append_number(out, c);
        }
        for (const NamedField& field : mesh.face_fields) {
            out += ' ';
            append_number(out, static_cast<float>(field.values[i]));
        }
        out += '\n';
    }
    return out;
}

}  // namespace meshdiff::ply

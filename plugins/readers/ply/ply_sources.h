// SPDX-License-Identifier: MIT
// Value sources of a PLY body (internal to reader.ply): the same element loops run over ascii
// text and binary bytes. Header-only, so the loops inline their per-value reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "meshdiff/byte_reader.h"
#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"
#include "ply_header.h"

namespace meshdiff::ply::detail {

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

}  // namespace meshdiff::ply::detail

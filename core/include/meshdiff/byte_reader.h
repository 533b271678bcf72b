// SPDX-License-Identifier: MIT
// Bounds-checked reads of little- and big-endian values from the bytes of a binary file.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "meshdiff/errors.h"

namespace meshdiff {

//! \brief Cursor over binary data. Every read checks the bounds and throws IOError
//! "SOURCE: unexpected end of file at byte N (reading WHAT)" instead of reading past the end.
class ByteReader
{
public:
    ByteReader(std::string_view data, std::string source) : data_(data), source_(std::move(source))
    {
    }

    //! Reads one arithmetic value stored in `little_endian` order (false: big endian).
    template <class T>
    T read(bool little_endian, std::string_view what)
    {
        static_assert(std::is_arithmetic_v<T>);
        need(sizeof(T), what);
        unsigned char b[sizeof(T)];
        std::memcpy(b, data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        if (little_endian != (std::endian::native == std::endian::little)) {
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
                std::swap(b[i], b[sizeof(T) - 1 - i]);
            }
        }
        T v;
        std::memcpy(&v, b, sizeof(T));
        return v;
    }

    //! \throw IOError unless `n` more bytes are there.
    void need(std::size_t n, std::string_view what) const
    {
        if (n > data_.size() - pos_) {
            throw IOError(source_ + ": unexpected end of file at byte " + std::to_string(pos_) +
                          " (reading " + std::string(what) + ")");
        }
    }
    void skip(std::size_t n, std::string_view what)
    {
        need(n, what);
        pos_ += n;
    }
    std::size_t offset() const { return pos_; }
    //! The whole buffer (for fixed-layout fast paths that check sizes themselves).
    const char* data() const { return data_.data(); }
    std::size_t remaining() const { return data_.size() - pos_; }
    const std::string& source() const { return source_; }

private:
    std::string_view data_;
    std::string source_;
    std::size_t pos_ = 0;
};

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// Tokeniser for the ASCII mesh formats (OFF, OBJ, PLY, STL, VRML, Inventor) with line tracking,
// so every syntax error names its file and line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Cursor over the bytes of a text file. LF, CRLF and CR all end a line.
class MESHDIFF_CORE_API TextScanner
{
public:
    //! \param source file name used in messages.
    TextScanner(std::string_view data, std::string source);

    //! Skips spaces, tabs, line ends and, when `comment` is not 0, comments that run from
    //! `comment` to the end of the line.
    void skip_space(char comment = 0);
    //! Skips spaces and tabs only (stays on the line).
    void skip_blanks();
    //! True when only whitespace (and comments) remain.
    bool at_end(char comment = 0);
    //! True at a line end or at the end of data (after skip_blanks).
    bool at_line_end();

    //! The next run of non-whitespace bytes after skip_space(comment); empty at the end.
    std::string_view token(char comment = 0);
    //! The next token that stops also at any byte of `delimiters` (which is not consumed).
    std::string_view token_until(std::string_view delimiters, char comment = 0);
    //! The rest of the current line without its line end; the cursor moves to the next line.
    std::string_view line_rest();
    //! Consumes `c` after skip_space(comment) and returns true, or returns false.
    bool accept(char c, char comment = 0);
    //! Peeks the next byte after skip_space(comment); 0 at the end.
    char peek(char comment = 0);

    //! Reads a number token. Accepts a leading '+', "nan" and "inf" (the caller decides about
    //! non-finite values). \throw IOError "SOURCE:LINE: expected WHAT, found 'tok'".
    double number(std::string_view what, char comment = 0);
    //! Reads an integer token. \throw IOError as above, also when it does not fit 64 bits.
    std::int64_t integer(std::string_view what, char comment = 0);

    std::size_t line() const { return line_; }
    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return data_.size() - pos_; }
    const std::string& source() const { return source_; }
    std::string_view rest() const { return data_.substr(pos_); }

    //! "SOURCE:LINE: " prefix for messages.
    std::string where() const;
    //! \throw IOError "SOURCE:LINE: message"
    [[noreturn]] void fail(std::string_view message) const;
    //! \throw InvalidInputError "SOURCE:LINE: message"
    [[noreturn]] void invalid(std::string_view message) const;

private:
    void advance_newline();
    std::string_view data_;
    std::string source_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

//! Parses a whole token as a double (leading '+', nan, inf allowed). \return false on failure.
MESHDIFF_CORE_API bool parse_double(std::string_view token, double& out);
//! Parses a whole token as a 64-bit integer (leading '+' allowed). \return false on failure.
MESHDIFF_CORE_API bool parse_int(std::string_view token, std::int64_t& out);

//! \brief The number of elements worth reserving when a header claims `claimed` elements of at
//! least `min_bytes_each` bytes and `bytes_left` bytes remain: never more than the file can hold,
//! so a header that claims 2^40 faces cannot make a reader allocate terabytes.
constexpr std::size_t safe_reserve(std::uint64_t claimed, std::size_t min_bytes_each,
                                   std::size_t bytes_left)
{
    const std::uint64_t fit = bytes_left / (min_bytes_each ? min_bytes_each : 1);
    return static_cast<std::size_t>(claimed < fit ? claimed : fit);
}

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
#include "meshdiff/text_scanner.h"

#include <charconv>
#include <cstdlib>
#include <cmath>
#include <limits>

#include "meshdiff/errors.h"

namespace meshdiff {
namespace {

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::string shown(std::string_view tok)
{
    if (tok.empty()) {
        return "end of file";
    }
    std::string s = "'";
    for (char c : tok.substr(0, 32)) {
        s += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
    }
    return s + (tok.size() > 32 ? "...'" : "'");
}

}  // namespace

bool parse_double(std::string_view tok, double& out)
{
    if (!tok.empty() && tok[0] == '+') {
        tok.remove_prefix(1);
        if (!tok.empty() && (tok[0] == '-' || tok[0] == '+')) {
            return false;
        }
    }
    if (tok.empty()) {
        return false;
    }
    auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
    if (ec == std::errc::result_out_of_range && end == tok.data() + tok.size()) {
        // note: from_chars leaves `out` unset when the literal is beyond double range; strtod
        // gives the IEEE answer (inf, or 0 on underflow), which readers then judge like any value.
        out = std::strtod(std::string(tok).c_str(), nullptr);
        return true;
    }
    return ec == std::errc{} && end == tok.data() + tok.size();
}

bool parse_int(std::string_view tok, std::int64_t& out)
{
    if (!tok.empty() && tok[0] == '+') {
        tok.remove_prefix(1);
    }
    if (tok.empty()) {
        return false;
    }
    auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
    return ec == std::errc{} && end == tok.data() + tok.size();
}

TextScanner::TextScanner(std::string_view data, std::string source)
    : data_(data), source_(std::move(source))
{
}

void TextScanner::advance_newline()
{
    // CRLF counts once; a lone CR ends a line too.
    if (data_[pos_] == '\r' && pos_ + 1 < data_.size() && data_[pos_ + 1] == '\n') {
        ++pos_;
    }
    ++pos_;
    ++line_;
}

void TextScanner::skip_blanks()
{
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) {
        ++pos_;
    }
}

void TextScanner::skip_space(char comment)
{
    while (pos_ < data_.size()) {
        const char c = data_[pos_];
        if (c == '\n' || c == '\r') {
            advance_newline();
        } else if (is_space(c)) {
            ++pos_;
        } else if (comment != 0 && c == comment) {
            while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') {
                ++pos_;
            }
        } else {
            break;
        }
    }
}

bool TextScanner::at_end(char comment)
{
    skip_space(comment);
    return pos_ >= data_.size();
}

bool TextScanner::at_line_end()
{
    skip_blanks();
    return pos_ >= data_.size() || data_[pos_] == '\n' || data_[pos_] == '\r';
}

std::string_view TextScanner::token(char comment)
{
    skip_space(comment);
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_])) {
        ++pos_;
    }
    return data_.substr(start, pos_ - start);
}

std::string_view TextScanner::token_until(std::string_view delimiters, char comment)
{
    skip_space(comment);
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_]) &&
           delimiters.find(data_[pos_]) == std::string_view::npos &&
           (comment == 0 || data_[pos_] != comment)) {
        ++pos_;
    }
    return data_.substr(start, pos_ - start);
}

std::string_view TextScanner::line_rest()
{
    const std::size_t start = pos_;
    while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') {
        ++pos_;
    }
    std::string_view out = data_.substr(start, pos_ - start);
    if (pos_ < data_.size()) {
        advance_newline();
    }
    return out;
}

bool TextScanner::accept(char c, char comment)
{
    skip_space(comment);
    if (pos_ < data_.size() && data_[pos_] == c) {
        ++pos_;
        return true;
    }
    return false;
}

char TextScanner::peek(char comment)
{
    skip_space(comment);
    return pos_ < data_.size() ? data_[pos_] : '\0';
}

double TextScanner::number(std::string_view what, char comment)
{
    const std::size_t line_before = (skip_space(comment), line_);
    const std::string_view tok = token(comment);
    double v = 0;
    if (!parse_double(tok, v)) {
        line_ = line_before;
        fail("expected " + std::string(what) + ", found " + shown(tok));
    }
    return v;
}

std::int64_t TextScanner::integer(std::string_view what, char comment)
{
    const std::size_t line_before = (skip_space(comment), line_);
    const std::string_view tok = token(comment);
    std::int64_t v = 0;
    if (!parse_int(tok, v)) {
        line_ = line_before;
        fail("expected " + std::string(what) + " (an integer), found " + shown(tok));
    }
    return v;
}

std::string TextScanner::where() const
{
    return source_ + ":" + std::to_string(line_) + ": ";
}

void TextScanner::fail(std::string_view message) const
{
    throw IOError(where() + std::string(message));
}

void TextScanner::invalid(std::string_view message) const
{
    throw InvalidInputError(where() + std::string(message));
}

}  // namespace meshdiff

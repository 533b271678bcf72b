// SPDX-License-Identifier: MIT
#include "scene_parser.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <unordered_map>

#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff::scene {
namespace {

enum class Tok {
    End,
    Word,
    String,
    OpenBrace,
    CloseBrace,
    OpenBracket,
    CloseBracket,
    OpenParen,
    CloseParen,
    Bar
};

struct Token
{
    Tok kind = Tok::End;
    std::string_view text;
    std::size_t line = 0;
};

bool is_white(char c)
{
    // Commas separate values exactly like spaces in both formats.
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == ',';
}

bool ends_word(char c)
{
    return is_white(c) || c == '{' || c == '}' || c == '[' || c == ']' || c == '(' || c == ')' ||
           c == '|' || c == '"' || c == '#';
}

// A token as a message shows it: quoted, printable, short, on one line.
std::string shown(const Token& t)
{
    if (t.kind == Tok::End) {
        return "end of file";
    }
    std::string s = t.kind == Tok::String ? "'\"" : "'";
    for (char c : t.text.substr(0, 32)) {
        const auto u = static_cast<unsigned char>(c);
        s += (u < 32 || u > 126) ? '?' : c;
    }
    if (t.text.size() > 32) {
        s += "...";
    }
    return s + (t.kind == Tok::String ? "\"'" : "'");
}

// Number tokens: decimal (with '+', exponents, nan, inf) and the hex integers of Inventor
// colours and SFImage. Anything else is a word, which a numeric field then rejects.
bool as_number(std::string_view t, double& out)
{
    if (t.empty()) {
        return false;
    }
    const char c = t[0];
    const bool numeric_start = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    const bool special_start = c == 'n' || c == 'N' || c == 'i' || c == 'I';
    if (!numeric_start && !special_start) {
        return false;
    }
    if (parse_double(t, out)) {
        return true;
    }
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
        std::uint64_t v = 0;
        const char* end = t.data() + t.size();
        auto [p, ec] = std::from_chars(t.data() + 2, end, v, 16);
        if (ec == std::errc{} && p == end) {
            out = static_cast<double>(v);
            return true;
        }
    }
    return false;
}

bool looks_numeric(std::string_view t)
{
    return !t.empty() &&
           ((t[0] >= '0' && t[0] <= '9') || t[0] == '+' || t[0] == '-' || t[0] == '.');
}

class Lexer
{
public:
    Lexer(std::string_view data, const std::string& source) : data_(data), source_(source) {}

    //! Token k ahead (k = 0 or 1) without consuming it.
    const Token& peek(int k = 0)
    {
        while (count_ <= k) {
            buf_[count_++] = scan();
        }
        return buf_[k];
    }

    Token next()
    {
        peek(0);
        const Token t = buf_[0];
        buf_[0] = buf_[1];
        --count_;
        return t;
    }

    //! The line of the last token scanned (1 before any).
    std::size_t last_line() const { return last_line_; }

private:
    void newline()
    {
        // CRLF counts once; a lone CR ends a line too.
        if (data_[pos_] == '\r' && pos_ + 1 < data_.size() && data_[pos_ + 1] == '\n') {
            ++pos_;
        }
        ++pos_;
        ++line_;
    }

    Token scan()
    {
        while (pos_ < data_.size()) {
            const char c = data_[pos_];
            if (c == '\n' || c == '\r') {
                newline();
            } else if (is_white(c)) {
                ++pos_;
            } else if (c == '#') {
                while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') {
                    ++pos_;
                }
            } else {
                break;
            }
        }
        Token t;
        if (pos_ >= data_.size()) {
            // The end of file is reported on the last line with a token, not on the empty
            // line after a final line break.
            t.line = last_line_;
            return t;
        }
        t.line = last_line_ = line_;
        const char c = data_[pos_];
        switch (c) {
            case '{':
                t.kind = Tok::OpenBrace;
                break;
            case '}':
                t.kind = Tok::CloseBrace;
                break;
            case '[':
                t.kind = Tok::OpenBracket;
                break;
            case ']':
                t.kind = Tok::CloseBracket;
                break;
            case '(':
                t.kind = Tok::OpenParen;
                break;
            case ')':
                t.kind = Tok::CloseParen;
                break;
            case '|':
                t.kind = Tok::Bar;
                break;
            case '"':
                return string_token();
            default: {
                const std::size_t start = pos_;
                while (pos_ < data_.size() && !ends_word(data_[pos_])) {
                    ++pos_;
                }
                t.kind = Tok::Word;
                t.text = data_.substr(start, pos_ - start);
                return t;
            }
        }
        t.text = data_.substr(pos_, 1);
        ++pos_;
        return t;
    }

    Token string_token()
    {
        Token t{Tok::String, {}, line_};
        const std::size_t start = ++pos_;
        while (pos_ < data_.size() && data_[pos_] != '"') {
            if (data_[pos_] == '\n' || data_[pos_] == '\r') {
                newline();
                continue;
            }
            if (data_[pos_] == '\\' && pos_ + 1 < data_.size() && data_[pos_ + 1] != '\n' &&
                data_[pos_ + 1] != '\r') {
                ++pos_;
            }
            ++pos_;
        }
        if (pos_ >= data_.size()) {
            syntax_error(source_, t.line, "unexpected end of file in a string opened here");
        }
        t.text = data_.substr(start, pos_ - start);
        ++pos_;
        return t;
    }

    std::string_view data_;
    const std::string& source_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    std::size_t last_line_ = 1;
    Token buf_[2];
    int count_ = 0;
};

class Parser
{
public:
    Parser(std::string_view data, Scene& scene, const ParseOptions& options)
        : lex_(data, scene.source), scene_(scene), options_(options)
    {
    }

    void run()
    {
        while (true) {
            const Token& t = lex_.peek();
            if (t.kind == Tok::End) {
                break;
            }
            if (t.kind == Tok::Word && skip_statement()) {
                continue;
            }
            if (starts_node()) {
                if (const Node* n = parse_node(0)) {
                    scene_.roots.push_back(n);
                }
                continue;
            }
            if (t.kind == Tok::CloseBrace || t.kind == Tok::CloseBracket) {
                fail(t, shown(t) + " without a matching opening bracket");
            }
            fail(t, "expected a node, found " + shown(t));
        }
        scene_.last_line = lex_.last_line();
    }

private:
    [[noreturn]] void fail(const Token& at, const std::string& message) const
    {
        syntax_error(scene_.source, at.line, message);
    }

    bool is_word(const Token& t, std::string_view text) const
    {
        return t.kind == Tok::Word && t.text == text;
    }

    //! The next tokens start a node: DEF, USE, NULL, or a type name followed by '{'.
    bool starts_node()
    {
        const Token& t = lex_.peek();
        if (t.kind != Tok::Word) {
            return false;
        }
        if (t.text == "DEF" || t.text == "USE" || t.text == "NULL") {
            return true;
        }
        return lex_.peek(1).kind == Tok::OpenBrace;
    }

    Token expect_word(std::string_view after)
    {
        Token t = lex_.next();
        if (t.kind != Tok::Word) {
            fail(t, "expected a name after " + std::string(after) + ", found " + shown(t));
        }
        return t;
    }

    //! Parses DEF/USE/NULL/Type { body }. \return nullptr for NULL.
    const Node* parse_node(std::size_t depth)
    {
        Token t = lex_.next();
        if (t.text == "NULL") {
            return nullptr;
        }
        if (t.text == "USE") {
            const Token name = expect_word("USE");
            const auto it = defs_.find(name.text);
            if (it == defs_.end()) {
                fail(name, "USE of '" + std::string(name.text) + "', which no DEF before it names");
            }
            return it->second;
        }
        std::string_view def_name;
        if (t.text == "DEF") {
            def_name = expect_word("DEF").text;
            t = lex_.next();
            if (t.kind != Tok::Word) {
                fail(t, "expected a node type after DEF " + std::string(def_name) + ", found " +
                            shown(t));
            }
        }
        const Token open = lex_.next();
        if (open.kind != Tok::OpenBrace) {
            fail(open, "expected '{' after the node type " + shown(t) + ", found " + shown(open));
        }
        if (depth + 1 > options_.max_depth) {
            fail(t, "nodes nested deeper than " + std::to_string(options_.max_depth) + " levels");
        }
        Node& node = scene_.storage.emplace_back();
        node.type = t.text;
        node.def_name = def_name;
        node.line = t.line;
        parse_body(node, open, depth + 1);
        std::size_t below = 0;
        for (const Node* c : node.children) {
            below = std::max(below, c->height);
        }
        for (const Field& f : node.fields) {
            for (const Node* c : f.value.nodes) {
                below = std::max(below, c->height);
            }
        }
        node.height = below + 1;
        // USE can stack a deep tree under another; bounding the height keeps every walk of the
        // finished graph as shallow as the parse.
        if (node.height > options_.max_depth) {
            fail(t, "nodes nested deeper than " + std::to_string(options_.max_depth) +
                        " levels (counting USE)");
        }
        // Registered after the body, so a node can never USE itself: the graph stays acyclic.
        if (!def_name.empty()) {
            defs_[def_name] = &node;
        }
        return &node;
    }

    void parse_body(Node& node, const Token& open, std::size_t depth)
    {
        while (true) {
            const Token& t = lex_.peek();
            if (t.kind == Tok::CloseBrace) {
                lex_.next();
                return;
            }
            if (t.kind == Tok::End) {
                fail(t, "unexpected end of file: the '{' of " + std::string(node.type) +
                            " on line " + std::to_string(open.line) + " is not closed");
            }
            if (t.kind == Tok::Word && skip_statement()) {
                continue;
            }
            if (starts_node()) {
                if (const Node* c = parse_node(depth)) {
                    node.children.push_back(c);
                }
                continue;
            }
            if (t.kind != Tok::Word || looks_numeric(t.text)) {
                fail(t, "expected a field name or a node in " + std::string(node.type) +
                            ", found " + shown(t));
            }
            const Token name = lex_.next();
            if (options_.vrml2_statements && is_interface_keyword(name.text)) {
                parse_interface(node, name, depth);
                continue;
            }
            Field& f = node.fields.emplace_back();
            f.name = name.text;
            f.line = name.line;
            if (is_word(lex_.peek(), "~")) {
                // Inventor's "ignored" flag without a value: the field keeps its default.
                lex_.next();
                node.fields.pop_back();
                continue;
            }
            parse_value(f.value, name, depth);
            if (is_word(lex_.peek(), "~")) {
                // Inventor's ignore flag after a value; only appearance nodes honour it, and none
                // of those matter to the geometry.
                lex_.next();
            }
        }
    }

    static bool is_interface_keyword(std::string_view w)
    {
        return w == "eventIn" || w == "eventOut" || w == "field" || w == "exposedField" ||
               w == "inputOnly" || w == "outputOnly" || w == "inputOutput" || w == "initializeOnly";
    }

    //! A Script declaration: `field SFBool name TRUE`, `eventIn SFTime name`. Fields get their
    //! value parsed (it can be a node); events have none.
    void parse_interface(Node& node, const Token& keyword, std::size_t depth)
    {
        expect_word(keyword.text);
        const Token name = expect_word(keyword.text);
        const bool has_value = keyword.text == "field" || keyword.text == "exposedField" ||
                               keyword.text == "initializeOnly" || keyword.text == "inputOutput";
        if (has_value) {
            Field& f = node.fields.emplace_back();
            f.name = name.text;
            f.line = name.line;
            parse_value(f.value, name, depth);
        }
    }

    void add_number(Value& v, double x, std::size_t line)
    {
        if (v.line_marks.empty() || v.line_marks.back().second != line) {
            v.line_marks.emplace_back(v.numbers.size(), line);
        }
        v.numbers.push_back(x);
    }

    void add_word(Value& v, const Token& t)
    {
        v.words.push_back({t.text, t.line, v.numbers.size(), t.kind == Tok::String});
    }

    void add_node(Value& v, std::size_t depth)
    {
        if (const Node* n = parse_node(depth)) {
            v.nodes.push_back(n);
        }
    }

    void parse_value(Value& v, const Token& name, std::size_t depth)
    {
        const Token& t = lex_.peek();
        v.line = t.line;
        double x = 0;
        switch (t.kind) {
            case Tok::OpenBracket:
                parse_list(v, depth);
                return;
            case Tok::String:
                add_word(v, lex_.next());
                return;
            case Tok::OpenParen:
                parse_bitmask(v);
                return;
            case Tok::Word:
                if (starts_node()) {
                    add_node(v, depth);
                } else if (as_number(t.text, x)) {
                    // An SF value or an unbracketed single MF value: all the numbers that follow.
                    while (lex_.peek().kind == Tok::Word && as_number(lex_.peek().text, x)) {
                        add_number(v, x, lex_.next().line);
                    }
                } else {
                    add_word(v, lex_.next());
                }
                return;
            default:
                fail(t, "expected a value for the field '" + std::string(name.text) + "', found " +
                            shown(t));
        }
    }

    void parse_list(Value& v, std::size_t depth)
    {
        const Token open = lex_.next();
        v.list = true;
        while (true) {
            const Token& t = lex_.peek();
            double x = 0;
            switch (t.kind) {
                case Tok::CloseBracket:
                    lex_.next();
                    return;
                case Tok::End:
                    fail(t, "unexpected end of file: the '[' on line " + std::to_string(open.line) +
                                " is not closed");
                case Tok::String:
                    add_word(v, lex_.next());
                    break;
                case Tok::Word:
                    if (as_number(t.text, x)) {
                        add_number(v, x, lex_.next().line);
                    } else if (skip_statement()) {
                    } else if (starts_node()) {
                        add_node(v, depth);
                    } else {
                        add_word(v, lex_.next());
                    }
                    break;
                case Tok::CloseBrace:
                    fail(t, "'}' inside the list opened with '[' on line " +
                                std::to_string(open.line) + " (missing ']'?)");
                default:
                    fail(t, "unexpected " + shown(t) + " in the list opened on line " +
                                std::to_string(open.line));
            }
        }
    }

    //! Inventor SFBitMask values: `(SIDES | TOP)`.
    void parse_bitmask(Value& v)
    {
        const Token open = lex_.next();
        while (true) {
            const Token t = lex_.next();
            if (t.kind == Tok::CloseParen) {
                return;
            }
            if (t.kind == Tok::Word) {
                add_word(v, t);
            } else if (t.kind == Tok::End) {
                fail(t, "unexpected end of file: the '(' on line " + std::to_string(open.line) +
                            " is not closed");
            } else if (t.kind != Tok::Bar) {
                fail(t, "unexpected " + shown(t) + " in the bit mask opened on line " +
                            std::to_string(open.line));
            }
        }
    }

    //! Skips ROUTE, PROTO and EXTERNPROTO (VRML 2.0 only). \return false when the next token
    //! starts none of them.
    bool skip_statement()
    {
        if (!options_.vrml2_statements) {
            return false;
        }
        const Token& t = lex_.peek();
        if (is_word(t, "ROUTE")) {
            const Token kw = lex_.next();
            expect_word("ROUTE");
            const Token to = expect_word("ROUTE");
            if (to.text != "TO") {
                fail(to, "expected TO in the ROUTE of line " + std::to_string(kw.line) +
                             ", found " + shown(to));
            }
            expect_word("TO");
            return true;
        }
        if (is_word(t, "PROTO")) {
            lex_.next();
            expect_word("PROTO");
            skip_group(Tok::OpenBracket, "the interface of a PROTO");
            skip_group(Tok::OpenBrace, "the body of a PROTO");
            return true;
        }
        if (is_word(t, "EXTERNPROTO")) {
            lex_.next();
            expect_word("EXTERNPROTO");
            skip_group(Tok::OpenBracket, "the interface of an EXTERNPROTO");
            if (lex_.peek().kind == Tok::OpenBracket) {
                skip_group(Tok::OpenBracket, "the URL list of an EXTERNPROTO");
            } else if (const Token url = lex_.next(); url.kind != Tok::String) {
                fail(url, "expected the URL of an EXTERNPROTO, found " + shown(url));
            }
            return true;
        }
        return false;
    }

    //! Skips one balanced {...} or [...] group without recursion (its content is not parsed).
    void skip_group(Tok opener, std::string_view what)
    {
        const Token first = lex_.next();
        if (first.kind != opener) {
            fail(first, "expected '" + std::string(opener == Tok::OpenBrace ? "{" : "[") +
                            "' to open " + std::string(what) + ", found " + shown(first));
        }
        std::vector<Token> open{first};
        while (!open.empty()) {
            const Token t = lex_.next();
            switch (t.kind) {
                case Tok::OpenBrace:
                case Tok::OpenBracket:
                    open.push_back(t);
                    if (open.size() > options_.max_depth) {
                        fail(t, "brackets nested deeper than " +
                                    std::to_string(options_.max_depth) + " levels");
                    }
                    break;
                case Tok::CloseBrace:
                case Tok::CloseBracket: {
                    const Tok want =
                        open.back().kind == Tok::OpenBrace ? Tok::CloseBrace : Tok::CloseBracket;
                    if (t.kind != want) {
                        fail(t, shown(t) + " does not match the " + shown(open.back()) +
                                    " on line " + std::to_string(open.back().line));
                    }
                    open.pop_back();
                    break;
                }
                case Tok::End:
                    fail(t, "unexpected end of file: the " + shown(open.back()) + " on line " +
                                std::to_string(open.back().line) + " is not closed");
                default:
                    break;
            }
        }
    }

    Lexer lex_;
    Scene& scene_;
    const ParseOptions& options_;
    std::unordered_map<std::string_view, const Node*> defs_;
};

}  // namespace

std::size_t Value::line_of(std::size_t index) const
{
    const auto it = std::upper_bound(
        line_marks.begin(), line_marks.end(), index,
        [](std::size_t i, const std::pair<std::size_t, std::size_t>& m) { return i < m.first; });
    return it == line_marks.begin() ? line : std::prev(it)->second;
}

const Field* Node::field(std::string_view name) const
{
    for (auto it = fields.rbegin(); it != fields.rend(); ++it) {
        if (it->name == name) {
            return &*it;
        }
    }
    return nullptr;
}

const Node* Node::node_field(std::string_view name) const
{
    const Field* f = field(name);
    return f && !f->value.nodes.empty() ? f->value.nodes.front() : nullptr;
}

Scene parse_scene(std::string_view bytes, std::string source, const ParseOptions& options)
{
    Scene scene;
    scene.source = std::move(source);
    Parser(bytes, scene, options).run();
    return scene;
}

void syntax_error(const std::string& source, std::size_t line, std::string_view message)
{
    throw IOError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

void invalid_input(const std::string& source, std::size_t line, std::string_view message)
{
    throw InvalidInputError(source + ":" + std::to_string(line) + ": " + std::string(message));
}

const std::vector<double>& numbers_of(const std::string& source, const Field& field)
{
    const Value& v = field.value;
    if (!v.words.empty()) {
        const Word& w = v.words.front();
        const std::string text(w.text.substr(0, 32));
        syntax_error(source, w.line,
                     "the field '" + std::string(field.name) + "' expects numbers, found " +
                         (w.quoted ? "the string \"" + text + "\"" : "'" + text + "'"));
    }
    if (!v.nodes.empty()) {
        syntax_error(source, v.nodes.front()->line,
                     "the field '" + std::string(field.name) +
                         "' expects numbers, found the node " + std::string(v.nodes.front()->type));
    }
    return v.numbers;
}

const double* fixed_numbers(const std::string& source, const Node& node, std::string_view name,
                            std::size_t count)
{
    const Field* f = node.field(name);
    if (!f) {
        return nullptr;
    }
    const std::vector<double>& n = numbers_of(source, *f);
    if (n.size() != count) {
        syntax_error(source, f->line,
                     "the field '" + std::string(name) + "' of " + std::string(node.type) +
                         " needs " + std::to_string(count) + " numbers, found " +
                         std::to_string(n.size()));
    }
    return n.data();
}

Vec3 vec3_field(const std::string& source, const Node& node, std::string_view name, Vec3 fallback)
{
    const double* p = fixed_numbers(source, node, name, 3);
    return p ? Vec3{p[0], p[1], p[2]} : fallback;
}

double number_field(const std::string& source, const Node& node, std::string_view name,
                    double fallback)
{
    const double* p = fixed_numbers(source, node, name, 1);
    return p ? p[0] : fallback;
}

std::string_view word_field(const std::string& source, const Node& node, std::string_view name,
                            std::string_view fallback)
{
    const Field* f = node.field(name);
    if (!f) {
        return fallback;
    }
    if (f->value.words.size() != 1 || !f->value.numbers.empty() || !f->value.nodes.empty()) {
        syntax_error(source, f->line,
                     "the field '" + std::string(name) + "' of " + std::string(node.type) +
                         " needs one word");
    }
    return f->value.words.front().text;
}

}  // namespace meshdiff::scene

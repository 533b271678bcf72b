// SPDX-License-Identifier: MIT
// Generic parser for the node/field scene-graph text formats (VRML 2.0 / VRML97, VRML 1.0 and
// Open Inventor ascii). It knows no node types: it builds a tree of `Type { field value ... }`
// nodes with DEF/USE resolved, and the format readers give the nodes their meaning.
#pragma once

#include <cstddef>
#include <deque>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "meshdiff/vec3.h"

namespace meshdiff::scene {

struct Node;

//! A bare word or a quoted string inside a field value, with where it was.
struct Word
{
    std::string_view text;  //!< without the quotes; escapes are kept as written
    std::size_t line = 0;
    std::size_t index = 0;  //!< how many numbers of the value came before it
    bool quoted = false;
};

//! \brief The value of one field, whatever its type. Numbers (including hex integers) go to
//! `numbers`, node values (SFNode, MFNode) to `nodes`, everything else to `words`, each in the
//! order of the file. A field of the formats holds only one of these kinds; which one a reader
//! expects is its business (see numbers_of()).
struct Value
{
    std::size_t line = 0;  //!< line of the first token of the value
    bool list = false;     //!< written in brackets
    std::vector<double> numbers;
    std::vector<Word> words;
    std::vector<const Node*> nodes;  //!< NULL values are left out
    //! (index of the first number on a line, that line), one entry per line change.
    std::vector<std::pair<std::size_t, std::size_t>> line_marks;

    //! Line of numbers[index]; `line` when there are no numbers.
    std::size_t line_of(std::size_t index) const;
};

//! One `name value` pair of a node body.
struct Field
{
    std::string_view name;
    std::size_t line = 0;
    Value value;
};

//! \brief One node. A USE refers to the same Node object as its DEF, so a node's address is its
//! identity (two face sets sharing one Coordinate see one pointer).
struct Node
{
    std::string_view type;      //!< "Transform", "IndexedFaceSet", ...
    std::string_view def_name;  //!< empty without DEF
    std::size_t line = 0;       //!< line of the type name
    std::size_t height = 1;     //!< 1 for a leaf; 1 + the tallest node below it (through USE too)
    std::vector<Field> fields;
    //! Nodes written directly in the body, in order (Inventor and VRML 1.0 children).
    std::vector<const Node*> children;

    //! The last field of that name (a repeated field overrides), or nullptr.
    const Field* field(std::string_view name) const;
    //! The first node of that field's value, or nullptr when absent or NULL.
    const Node* node_field(std::string_view name) const;
};

//! What the parser accepts besides nodes.
struct ParseOptions
{
    //! VRML 2.0: PROTO and EXTERNPROTO declarations and ROUTE statements are skipped (their
    //! bodies are not instantiated); elsewhere those words are ordinary identifiers.
    bool vrml2_statements = false;
    //! Nodes nested (directly or through USE) deeper than this are refused, so neither the
    //! parser nor a reader walking the tree can run out of stack.
    std::size_t max_depth = 256;
};

//! A parsed file: its top-level nodes and the storage of every node.
struct Scene
{
    std::string source;
    std::deque<Node> storage;  //!< deque: nodes keep their address as more are added
    std::vector<const Node*> roots;
    std::size_t last_line = 1;  //!< the last line with a token
};

//! \brief Parses the whole text. The first line (the header) is a comment to the parser: the
//! readers check it before calling this. `#` starts a comment outside strings; commas are
//! white space; `"..."` strings may span lines and escape `"` and `\` with `\`.
//! \pre `bytes` outlives the returned Scene (names and words point into it).
//! \param source file name used in messages.
//! \throw IOError "SOURCE:LINE: what" on unbalanced braces or brackets, an unexpected end of
//!        file, an unterminated string, a token where a node or field was expected, USE of an
//!        undefined name, or nesting deeper than `options.max_depth`.
Scene parse_scene(std::string_view bytes, std::string source, const ParseOptions& options = {});

//! \throw IOError "SOURCE:LINE: message"
[[noreturn]] void syntax_error(const std::string& source, std::size_t line,
                               std::string_view message);
//! \throw InvalidInputError "SOURCE:LINE: message"
[[noreturn]] void invalid_input(const std::string& source, std::size_t line,
                                std::string_view message);

//! \brief The numbers of a field that must hold only numbers (point, coordIndex, translation).
//! \throw IOError "SOURCE:LINE: field 'point' expects numbers, found 'abc'" when it holds a
//!        word, a string or a node.
const std::vector<double>& numbers_of(const std::string& source, const Field& field);

//! \brief A field of exactly `count` numbers, or nullptr when the node does not have it.
//! \throw IOError when the field holds anything else or another count of numbers.
const double* fixed_numbers(const std::string& source, const Node& node, std::string_view name,
                            std::size_t count);

//! An SFVec3f field, or `fallback` when absent. \throw IOError as fixed_numbers().
Vec3 vec3_field(const std::string& source, const Node& node, std::string_view name, Vec3 fallback);

//! An SFFloat / SFInt32 field, or `fallback` when absent. \throw IOError as fixed_numbers().
double number_field(const std::string& source, const Node& node, std::string_view name,
                    double fallback);

//! The single word of an enum or bool field (PER_FACE, TRUE), or `fallback` when absent.
//! \throw IOError when the field holds something else.
std::string_view word_field(const std::string& source, const Node& node, std::string_view name,
                            std::string_view fallback);

}  // namespace meshdiff::scene

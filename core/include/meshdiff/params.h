// SPDX-License-Identifier: MIT
// Parameters are data: declared once per component as ParamSpecs, from which the CLI flags, the
// JSON report and the GUI widgets are all generated (STYLE §9.4).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "meshdiff/export.h"

namespace meshdiff {

//! The value types a parameter can hold. `Choice` values are strings from `choices`.
enum class ParamType { Bool, Int, Double, String, Choice };

//! What a number means, shown next to it in help and widgets.
enum class Unit { None, Length, RelativeToDiagonal, Degrees, Count, Seconds, Bytes };

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

//! \brief Declaration of one parameter of a component.
struct ParamSpec
{
    std::string key;    //!< snake_case; `--set ID.key=value`, JSON key and GUI persistence key
    std::string label;  //!< short human name, "Sample count"
    std::string help;   //!< one or two plain sentences: what it does, which units; never empty
    ParamType type = ParamType::Double;
    ParamValue default_value;
    std::optional<double> min, max;    //!< inclusive range for Int and Double
    std::vector<std::string> choices;  //!< the allowed values of a Choice
    Unit unit = Unit::None;
    bool advanced = false;  //!< shown in a collapsed section of the GUI
};

//! \brief Checks one declaration: key is snake_case, label and help are not empty, the default has
//! the declared type, lies inside [min, max] and, for a Choice, is one of `choices`.
//! \throw ParamError naming the key and what is wrong.
MESHDIFF_CORE_API void validate_spec(const ParamSpec& spec);

//! Checks every declaration and that no key appears twice. \throw ParamError.
MESHDIFF_CORE_API void validate_specs(const std::vector<ParamSpec>& specs);

//! \brief Parses a command-line or URI string into a value of the spec's type, then validates it.
//! Bool accepts true/false/1/0/yes/no/on/off. \throw ParamError "KEY: 'abc' is not a number".
MESHDIFF_CORE_API ParamValue parse_param(const ParamSpec& spec, std::string_view text);

//! Checks a value against a spec (type, range, choice). Int is accepted where Double is declared.
//! \throw ParamError naming the key.
MESHDIFF_CORE_API ParamValue check_param(const ParamSpec& spec, const ParamValue& value);

//! Text form of a value: the inverse of parse_param ("true", "42", "0.5", "exact").
MESHDIFF_CORE_API std::string format_param(const ParamValue& value);
MESHDIFF_CORE_API std::string_view to_string(ParamType type);
MESHDIFF_CORE_API std::string_view to_string(Unit unit);

//! \brief A complete, validated set of values for one component's specs: every declared key has
//! a value (its default unless set), and nothing undeclared is present.
class MESHDIFF_CORE_API ParamSet
{
public:
    ParamSet() = default;
    //! All defaults of `specs`. \pre validate_specs(specs) passed.
    explicit ParamSet(std::vector<ParamSpec> specs);

    //! Sets one value. \throw ParamError for an unknown key or a bad value.
    void set(std::string_view key, const ParamValue& value);
    //! Parses and sets one value from text. \throw ParamError.
    void set_text(std::string_view key, std::string_view text);

    //! Typed getter. T is bool, std::int64_t, double or std::string (also for Choice).
    //! \throw ParamError when the key is unknown or has another type.
    template <class T>
    T get(std::string_view key) const;

    bool has(std::string_view key) const;
    const std::vector<ParamSpec>& specs() const { return specs_; }
    //! Values in declaration order.
    std::vector<std::pair<std::string, ParamValue>> values() const;

private:
    const ParamSpec& spec(std::string_view key) const;
    std::vector<ParamSpec> specs_;
    std::map<std::string, ParamValue, std::less<>> values_;
};

extern template MESHDIFF_CORE_API bool ParamSet::get<bool>(std::string_view) const;
extern template MESHDIFF_CORE_API std::int64_t ParamSet::get<std::int64_t>(std::string_view) const;
extern template MESHDIFF_CORE_API double ParamSet::get<double>(std::string_view) const;
extern template MESHDIFF_CORE_API std::string ParamSet::get<std::string>(std::string_view) const;

}  // namespace meshdiff

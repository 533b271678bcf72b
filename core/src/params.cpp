// SPDX-License-Identifier: MIT
#include "meshdiff/params.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "meshdiff/errors.h"
#include "meshdiff/text_scanner.h"

namespace meshdiff {
namespace {

[[noreturn]] void param_fail(const std::string& key, const std::string& what)
{
    throw ParamError(key + ": " + what);
}

bool is_snake_case(std::string_view key)
{
    if (key.empty() || !std::islower(static_cast<unsigned char>(key[0]))) {
        return false;
    }
    return std::all_of(key.begin(), key.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) ||
               std::isdigit(static_cast<unsigned char>(c)) || c == '_';
    });
}

bool holds_type(ParamType type, const ParamValue& v)
{
    switch (type) {
        case ParamType::Bool:
            return std::holds_alternative<bool>(v);
        case ParamType::Int:
            return std::holds_alternative<std::int64_t>(v);
        case ParamType::Double:
            return std::holds_alternative<double>(v);
        case ParamType::String:
        case ParamType::Choice:
            return std::holds_alternative<std::string>(v);
    }
    return false;
}

std::string format_number(double v)
{
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc{} ? std::string(buf, end) : std::to_string(v);
}

}  // namespace

std::string_view to_string(ParamType type)
{
    switch (type) {
        case ParamType::Bool:
            return "bool";
        case ParamType::Int:
            return "int";
        case ParamType::Double:
            return "double";
        case ParamType::String:
            return "string";
        case ParamType::Choice:
            return "choice";
    }
    return "?";
}

std::string_view to_string(Unit unit)
{
    switch (unit) {
        case Unit::None:
            return "";
        case Unit::Length:
            return "mesh units";
        case Unit::RelativeToDiagonal:
            return "fraction of bbox diagonal";
        case Unit::Degrees:
            return "degrees";
        case Unit::Count:
            return "count";
        case Unit::Seconds:
            return "seconds";
        case Unit::Bytes:
            return "bytes";
    }
    return "";
}

std::string format_param(const ParamValue& value)
{
    return std::visit(
        [](const auto& v) -> std::string {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool>) {
                return v ? "true" : "false";
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                return std::to_string(v);
            } else if constexpr (std::is_same_v<T, double>) {
                return format_number(v);
            } else {
                return v;
            }
        },
        value);
}

ParamValue check_param(const ParamSpec& spec, const ParamValue& in)
{
    ParamValue value = in;
    if (spec.type == ParamType::Double && std::holds_alternative<std::int64_t>(value)) {
        value = static_cast<double>(std::get<std::int64_t>(value));
    }
    if (!holds_type(spec.type, value)) {
        param_fail(spec.key, "expected a value of type " + std::string(to_string(spec.type)) +
                                 ", got '" + format_param(in) + "'");
    }
    if (spec.type == ParamType::Int || spec.type == ParamType::Double) {
        const double x = spec.type == ParamType::Int
                             ? static_cast<double>(std::get<std::int64_t>(value))
                             : std::get<double>(value);
        if (!std::isfinite(x)) {
            param_fail(spec.key, "value must be finite");
        }
        if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max)) {
            param_fail(spec.key, "value " + format_param(value) + " is outside [" +
                                     (spec.min ? format_number(*spec.min) : "-inf") + ", " +
                                     (spec.max ? format_number(*spec.max) : "inf") + "]");
        }
    }
    if (spec.type == ParamType::Choice) {
        const auto& s = std::get<std::string>(value);
        if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
            std::string known;
            for (const auto& c : spec.choices) {
                known += (known.empty() ? "" : ", ") + c;
            }
            param_fail(spec.key, "'" + s + "' is not one of: " + known);
        }
    }
    return value;
}

ParamValue parse_param(const ParamSpec& spec, std::string_view text)
{
    switch (spec.type) {
        case ParamType::Bool: {
            std::string t(text);
            std::transform(t.begin(), t.end(), t.begin(),
                           [](unsigned char c) { return std::tolower(c); });
            if (t == "true" || t == "1" || t == "yes" || t == "on") {
                return true;
            }
            if (t == "false" || t == "0" || t == "no" || t == "off") {
                return false;
            }
            param_fail(spec.key, "'" + std::string(text) + "' is not true or false");
        }
        case ParamType::Int: {
            std::int64_t v = 0;
            if (!parse_int(text, v)) {
                param_fail(spec.key, "'" + std::string(text) + "' is not an integer");
            }
            return check_param(spec, v);
        }
        case ParamType::Double: {
            double v = 0;
            if (!parse_double(text, v)) {
                param_fail(spec.key, "'" + std::string(text) + "' is not a number");
            }
            return check_param(spec, v);
        }
        case ParamType::String:
        case ParamType::Choice:
            return check_param(spec, std::string(text));
    }
    param_fail(spec.key, "unknown type");
}

void validate_spec(const ParamSpec& spec)
{
    if (!is_snake_case(spec.key)) {
        param_fail(spec.key.empty() ? "<empty key>" : spec.key, "key must be snake_case");
    }
    if (spec.label.empty()) {
        param_fail(spec.key, "empty label");
    }
    if (spec.help.empty()) {
        param_fail(spec.key, "empty help");
    }
    if (spec.min && spec.max && *spec.min > *spec.max) {
        param_fail(spec.key, "min > max");
    }
    if (spec.type == ParamType::Choice && spec.choices.empty()) {
        param_fail(spec.key, "a choice needs choices");
    }
    if (!holds_type(spec.type, spec.default_value)) {
        param_fail(spec.key,
                   "default does not have the declared type " + std::string(to_string(spec.type)));
    }
    try {
        check_param(spec, spec.default_value);
    } catch (const ParamError& e) {
        param_fail(spec.key, std::string("bad default: ") + e.what());
    }
}

void validate_specs(const std::vector<ParamSpec>& specs)
{
    std::set<std::string> keys;
    for (const auto& s : specs) {
        validate_spec(s);
        if (!keys.insert(s.key).second) {
            param_fail(s.key, "duplicate key");
        }
    }
}

ParamSet::ParamSet(std::vector<ParamSpec> specs) : specs_(std::move(specs))
{
    for (const auto& s : specs_) {
        values_[s.key] = s.default_value;
    }
}

const ParamSpec& ParamSet::spec(std::string_view key) const
{
    for (const auto& s : specs_) {
        if (s.key == key) {
            return s;
        }
    }
    std::string known;
    for (const auto& s : specs_) {
        known += (known.empty() ? "" : ", ") + s.key;
    }
    throw ParamError(std::string(key) +
                     ": unknown parameter (known: " + (known.empty() ? "none" : known) + ")");
}

bool ParamSet::has(std::string_view key) const
{
    return values_.find(key) != values_.end();
}

void ParamSet::set(std::string_view key, const ParamValue& value)
{
    const ParamSpec& s = spec(key);
    values_[s.key] = check_param(s, value);
}

void ParamSet::set_text(std::string_view key, std::string_view text)
{
    const ParamSpec& s = spec(key);
    values_[s.key] = parse_param(s, text);
}

std::vector<std::pair<std::string, ParamValue>> ParamSet::values() const
{
    std::vector<std::pair<std::string, ParamValue>> out;
    for (const auto& s : specs_) {
        out.emplace_back(s.key, values_.at(s.key));
    }
    return out;
}

template <class T>
T ParamSet::get(std::string_view key) const
{
    auto it = values_.find(key);
    if (it == values_.end()) {
        spec(key);  // throws the "unknown parameter" message
    }
    if (const T* v = std::get_if<T>(&it->second)) {
        return *v;
    }
    throw ParamError(std::string(key) + ": parameter is of type " +
                     std::string(to_string(spec(key).type)) + ", read as another type");
}

template bool ParamSet::get<bool>(std::string_view) const;
template std::int64_t ParamSet::get<std::int64_t>(std::string_view) const;
template double ParamSet::get<double>(std::string_view) const;
template std::string ParamSet::get<std::string>(std::string_view) const;

}  // namespace meshdiff

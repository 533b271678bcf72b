// SPDX-License-Identifier: MIT
#include "widget_model.h"

#include <cmath>
#include <sstream>

#include "meshdiff/errors.h"

namespace meshdiff::gui {

namespace {

std::string number_text(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

bool finite_range(const ParamSpec& spec)
{
    return spec.min && spec.max && std::isfinite(*spec.min) && std::isfinite(*spec.max) &&
           *spec.max > *spec.min;
}

}  // namespace

WidgetDesc describe(const ParamSpec& spec)
{
    WidgetDesc w;
    w.key = spec.key;
    w.label = spec.label;
    if (spec.unit != Unit::None && spec.unit != Unit::Count) {
        w.label += " [" + std::string(to_string(spec.unit)) + "]";
    }
    w.advanced = spec.advanced;
    std::string tip = spec.help;
    if (spec.unit != Unit::None) {
        tip += "\nUnit: " + std::string(to_string(spec.unit));
    }
    if (spec.min || spec.max) {
        tip += "\nRange: [" + (spec.min ? number_text(*spec.min) : std::string("-inf")) + ", " +
               (spec.max ? number_text(*spec.max) : std::string("inf")) + "]";
    }
    tip += "\nDefault: " + format_param(spec.default_value) + "\nKey: " + spec.key;
    w.tooltip = tip;
    switch (spec.type) {
        case ParamType::Bool:
            w.kind = WidgetKind::Checkbox;
            break;
        case ParamType::Int:
            // A slider needs both ends; beyond a million steps one pixel is too coarse to aim with.
            if (finite_range(spec) && *spec.max - *spec.min <= 1e6) {
                w.kind = WidgetKind::SliderInt;
                w.min = *spec.min;
                w.max = *spec.max;
            } else {
                w.kind = WidgetKind::InputInt;
            }
            break;
        case ParamType::Double:
            if (finite_range(spec)) {
                w.kind = WidgetKind::SliderDouble;
                w.min = *spec.min;
                w.max = *spec.max;
                w.logarithmic = *spec.min > 0 && *spec.max / *spec.min >= 1e3;
            } else {
                w.kind = WidgetKind::InputDouble;
            }
            break;
        case ParamType::String:
            w.kind = WidgetKind::TextInput;
            break;
        case ParamType::Choice:
            w.kind = WidgetKind::Combo;
            w.choices = spec.choices;
            break;
    }
    return w;
}

ParamEditor::ParamEditor(const ComponentInfo& info)
    : id_(info.id), short_name_(info.short_name()), specs_(info.params)
{
    for (const auto& s : specs_) {
        widgets_.push_back(describe(s));
        values_.push_back(s.default_value);
    }
}

std::size_t ParamEditor::index(std::string_view key) const
{
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        if (specs_[i].key == key) {
            return i;
        }
    }
    throw ParamError(id_ + ": no parameter '" + std::string(key) + "'");
}

const ParamValue& ParamEditor::value(std::string_view key) const
{
    return values_[index(key)];
}

void ParamEditor::set(std::string_view key, const ParamValue& value)
{
    const std::size_t i = index(key);
    try {
        values_[i] = check_param(specs_[i], value);
    } catch (const ParamError& e) {
        throw ParamError(id_ + ": " + e.what());
    }
}

void ParamEditor::set_text(std::string_view key, std::string_view text)
{
    const std::size_t i = index(key);
    try {
        values_[i] = parse_param(specs_[i], text);
    } catch (const ParamError& e) {
        throw ParamError(id_ + ": " + e.what());
    }
}

std::string ParamEditor::text(std::string_view key) const
{
    return format_param(value(key));
}

bool ParamEditor::is_default(std::string_view key) const
{
    const std::size_t i = index(key);
    return format_param(values_[i]) == format_param(specs_[i].default_value);
}

void ParamEditor::reset()
{
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        values_[i] = specs_[i].default_value;
    }
}

ParamOverrides ParamEditor::overrides() const
{
    ParamOverrides out;
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        if (!is_default(specs_[i].key)) {
            out[id_ + "." + specs_[i].key] = format_param(values_[i]);
        }
    }
    return out;
}

void ParamEditor::apply(const ParamOverrides& overrides)
{
    for (const auto& [name, text] : overrides) {
        const auto dot = name.rfind('.');
        if (dot == std::string::npos) {
            continue;
        }
        const std::string_view owner = std::string_view(name).substr(0, dot);
        if (owner == id_ || owner == short_name_) {
            set_text(std::string_view(name).substr(dot + 1), text);
        }
    }
}

ParamSet ParamEditor::param_set() const
{
    ComponentInfo info;
    info.id = id_;
    info.params = specs_;
    return Registry::params_for(info, overrides());
}

}  // namespace meshdiff::gui

// SPDX-License-Identifier: MIT
// The GUI's widget model (STYLE §9.4): ParamSpec -> widget description -> parameter value, and
// the "ID.key=value" text form Registry::params_for parses. No window and no ImGui here, so the
// whole model is unit tested; the ImGui loop in app.cpp only draws what describe() says.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "meshdiff/component.h"
#include "meshdiff/params.h"
#include "meshdiff/registry.h"

namespace meshdiff::gui {

//! The control one parameter is edited with.
enum class WidgetKind {
    Checkbox,      //!< Bool
    SliderInt,     //!< Int with a finite [min, max] of at most 10^6 steps
    InputInt,      //!< Int without both bounds (or a huge range)
    SliderDouble,  //!< Double with a finite [min, max]
    InputDouble,  //!< Double without both bounds (a drag field: drag to change, ctrl+click to type)
    TextInput,    //!< String
    Combo         //!< Choice
};

//! \brief Everything the ImGui loop needs to draw one parameter.
struct WidgetDesc
{
    std::string key;
    std::string label;    //!< the spec's label, with the unit in brackets when there is one
    std::string tooltip;  //!< help, unit, range and default, one per line
    WidgetKind kind = WidgetKind::InputDouble;
    double min = 0, max = 0;  //!< the slider range (SliderInt, SliderDouble)
    //! A logarithmic slider: a positive range spanning three or more decades.
    bool logarithmic = false;
    std::vector<std::string> choices;  //!< Combo
    bool advanced = false;             //!< drawn in a collapsed section
};

//! The widget for one spec. \pre validate_spec(spec) passed.
WidgetDesc describe(const ParamSpec& spec);

//! \brief The edited values of one component's parameters.
//!
//! Every value is always valid for its spec: set() checks with check_param and keeps the old value
//! when the new one is refused, so what the GUI passes to a plugin is what the CLI would accept.
class ParamEditor
{
public:
    //! \pre validate_info(info) passed (the registry ensures it).
    explicit ParamEditor(const ComponentInfo& info);

    const std::string& id() const { return id_; }
    const std::vector<ParamSpec>& specs() const { return specs_; }
    const std::vector<WidgetDesc>& widgets() const { return widgets_; }

    //! \throw ParamError for an unknown key.
    const ParamValue& value(std::string_view key) const;
    //! Sets a value from a widget. \throw ParamError for an unknown key or a value outside the
    //! spec.
    void set(std::string_view key, const ParamValue& value);
    //! Sets a value from text (parse_param). \throw ParamError.
    void set_text(std::string_view key, std::string_view text);
    //! The text form of a value (format_param): what `--set ID.key=` takes.
    std::string text(std::string_view key) const;
    bool is_default(std::string_view key) const;
    //! Every value back to its default.
    void reset();

    //! "ID.key" -> text for every value that differs from its default (the CLI's `--set`).
    ParamOverrides overrides() const;
    //! Takes the entries of `overrides` that name this component ("ID.key" or "SHORT.key") and
    //! leaves the others. \throw ParamError for an unknown key of this component or a bad value.
    void apply(const ParamOverrides& overrides);
    //! The validated set a plugin receives: Registry::params_for(info, overrides()).
    ParamSet param_set() const;

private:
    std::size_t index(std::string_view key) const;

    std::string id_, short_name_;
    std::vector<ParamSpec> specs_;
    std::vector<WidgetDesc> widgets_;
    std::vector<ParamValue> values_;
};

}  // namespace meshdiff::gui

// SPDX-License-Identifier: MIT
// The widget model: every ParamType gets its widget, edits are checked against the spec, and the
// text form round-trips through parse_param and Registry::params_for (what the CLI parses).
#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "test_support.h"
#include "widget_model.h"

namespace meshdiff::gui {
namespace {

ComponentInfo info_with_every_type()
{
    ComponentInfo info;
    info.id = "metric.fake";
    info.kind = ComponentKind::Metric;
    info.display_name = "Fake";
    info.description = "A component with one parameter of each type.";
    info.version = "1.0";
    info.params = {
        ParamSpec{.key = "enabled",
                  .label = "Enabled",
                  .help = "Turns it on.",
                  .type = ParamType::Bool,
                  .default_value = true},
        ParamSpec{.key = "samples",
                  .label = "Samples",
                  .help = "How many.",
                  .type = ParamType::Int,
                  .default_value = std::int64_t{8},
                  .min = 1.0,
                  .max = 64.0,
                  .unit = Unit::Count},
        ParamSpec{.key = "seed",
                  .label = "Seed",
                  .help = "Any integer.",
                  .type = ParamType::Int,
                  .default_value = std::int64_t{0}},
        ParamSpec{.key = "step",
                  .label = "Step",
                  .help = "Relative step.",
                  .type = ParamType::Double,
                  .default_value = 0.01,
                  .min = 1e-6,
                  .max = 1.0,
                  .unit = Unit::RelativeToDiagonal,
                  .advanced = true},
        ParamSpec{.key = "offset",
                  .label = "Offset",
                  .help = "Any length.",
                  .type = ParamType::Double,
                  .default_value = 0.0,
                  .unit = Unit::Length},
        ParamSpec{.key = "name",
                  .label = "Name",
                  .help = "A free text.",
                  .type = ParamType::String,
                  .default_value = std::string("data")},
        ParamSpec{.key = "mode",
                  .label = "Mode",
                  .help = "One of three.",
                  .type = ParamType::Choice,
                  .default_value = std::string("fast"),
                  .choices = {"fast", "exact", "both"}},
    };
    validate_info(info);
    return info;
}

TEST(WidgetModel, EveryTypeGetsItsWidget)
{
    const ComponentInfo info = info_with_every_type();
    const ParamEditor ed(info);
    ASSERT_EQ(ed.widgets().size(), 7u);
    EXPECT_EQ(ed.widgets()[0].kind, WidgetKind::Checkbox);
    EXPECT_EQ(ed.widgets()[1].kind, WidgetKind::SliderInt);
    EXPECT_EQ(ed.widgets()[1].min, 1);
    EXPECT_EQ(ed.widgets()[1].max, 64);
    EXPECT_EQ(ed.widgets()[2].kind, WidgetKind::InputInt);  // unbounded: no slider
    EXPECT_EQ(ed.widgets()[3].kind, WidgetKind::SliderDouble);
    EXPECT_TRUE(ed.widgets()[3].logarithmic);  // six decades
    EXPECT_TRUE(ed.widgets()[3].advanced);
    EXPECT_EQ(ed.widgets()[4].kind, WidgetKind::InputDouble);
    EXPECT_EQ(ed.widgets()[5].kind, WidgetKind::TextInput);
    EXPECT_EQ(ed.widgets()[6].kind, WidgetKind::Combo);
    EXPECT_EQ(ed.widgets()[6].choices, (std::vector<std::string>{"fast", "exact", "both"}));
    // The tooltip carries the help, the unit and the range.
    EXPECT_NE(ed.widgets()[3].tooltip.find("Relative step."), std::string::npos);
    EXPECT_NE(ed.widgets()[3].tooltip.find("Range: [1e-06, 1]"), std::string::npos);
    EXPECT_NE(ed.widgets()[4].label.find("[mesh units]"), std::string::npos);
}

TEST(WidgetModel, ValuesRoundTripThroughTheRegistryText)
{
    const ComponentInfo info = info_with_every_type();
    ParamEditor ed(info);
    EXPECT_TRUE(ed.overrides().empty());  // all defaults: nothing to pass on
    ed.set("enabled", false);
    ed.set("samples", std::int64_t{33});
    ed.set("seed", std::int64_t{-7});
    ed.set("step", 0.125);
    ed.set("offset", -2.5);
    ed.set("name", std::string("percentile:95"));
    ed.set_text("mode", "exact");
    const ParamOverrides o = ed.overrides();
    EXPECT_EQ(o.size(), 7u);
    EXPECT_EQ(o.at("metric.fake.samples"), "33");
    EXPECT_EQ(o.at("metric.fake.enabled"), "false");
    // What the CLI would build from `--set metric.fake.KEY=TEXT` is exactly the edited values.
    const ParamSet set = Registry::params_for(info, o);
    EXPECT_EQ(set.get<bool>("enabled"), false);
    EXPECT_EQ(set.get<std::int64_t>("samples"), 33);
    EXPECT_EQ(set.get<std::int64_t>("seed"), -7);
    EXPECT_EQ(set.get<double>("step"), 0.125);
    EXPECT_EQ(set.get<double>("offset"), -2.5);
    EXPECT_EQ(set.get<std::string>("name"), "percentile:95");
    EXPECT_EQ(set.get<std::string>("mode"), "exact");
    const ParamSet mine = ed.param_set();
    EXPECT_EQ(mine.get<std::int64_t>("samples"), 33);
    // And parse_param inverts the text of every value.
    for (const auto& spec : info.params) {
        EXPECT_EQ(format_param(parse_param(spec, ed.text(spec.key))), ed.text(spec.key))
            << spec.key;
    }
}

TEST(WidgetModel, RefusedValuesKeepTheOldOne)
{
    ParamEditor ed(info_with_every_type());
    EXPECT_THROW(ed.set("samples", std::int64_t{65}), ParamError);  // above max
    EXPECT_EQ(std::get<std::int64_t>(ed.value("samples")), 8);
    EXPECT_THROW(ed.set("step", 0.0), ParamError);  // below min
    EXPECT_EQ(std::get<double>(ed.value("step")), 0.01);
    EXPECT_THROW(ed.set_text("mode", "slow"), ParamError);  // not a choice
    EXPECT_EQ(ed.text("mode"), "fast");
    EXPECT_THROW(ed.set("enabled", std::string("yes")), ParamError);  // wrong type
    EXPECT_THROW(ed.set_text("samples", "abc"), ParamError);
    EXPECT_THROW((void)ed.value("nope"), ParamError);
    const std::string msg =
        test::error_message<ParamError>([&] { ed.set("samples", std::int64_t{0}); });
    EXPECT_NE(msg.find("metric.fake"), std::string::npos) << msg;
}

TEST(WidgetModel, ApplyTakesOnlyThisComponentsEntries)
{
    ParamEditor ed(info_with_every_type());
    ed.apply({{"fake.samples", "12"},
              {"metric.fake.mode", "both"},
              {"metric.other.samples", "3"},
              {"reader.off.weld", "false"}});
    EXPECT_EQ(std::get<std::int64_t>(ed.value("samples")), 12);  // short name
    EXPECT_EQ(ed.text("mode"), "both");
    EXPECT_FALSE(ed.is_default("samples"));
    EXPECT_TRUE(ed.is_default("seed"));
    EXPECT_THROW(ed.apply({{"metric.fake.samples", "1000"}}), ParamError);
    ed.reset();
    EXPECT_TRUE(ed.overrides().empty());
}

}  // namespace
}  // namespace meshdiff::gui

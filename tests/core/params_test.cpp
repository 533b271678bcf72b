// SPDX-License-Identifier: MIT
#include "meshdiff/params.h"

#include <gtest/gtest.h>

#include "meshdiff/component.h"
#include "meshdiff/errors.h"

using namespace meshdiff;

namespace {

ParamSpec dbl(std::string key, double def, double lo, double hi)
{
    return {.key = std::move(key),
            .label = "L",
            .help = "help",
            .type = ParamType::Double,
            .default_value = def,
            .min = lo,
            .max = hi};
}

}  // namespace

TEST(ParamSpec, ValidDeclarationsPass)
{
    EXPECT_NO_THROW(validate_spec(dbl("eta", 0.5, 0, 10)));
    EXPECT_NO_THROW(validate_spec({.key = "mode",
                                   .label = "Mode",
                                   .help = "h",
                                   .type = ParamType::Choice,
                                   .default_value = std::string("exact"),
                                   .choices = {"exact", "montecarlo"}}));
}

TEST(ParamSpec, BadDeclarationsAreRejected)
{
    EXPECT_THROW(validate_spec(dbl("eta", 11, 0, 10)), ParamError);  // default out of range
    EXPECT_THROW(validate_spec(dbl("Eta", 1, 0, 10)), ParamError);   // not snake_case
    auto no_help = dbl("eta", 1, 0, 10);
    no_help.help.clear();
    EXPECT_THROW(validate_spec(no_help), ParamError);
    EXPECT_THROW(validate_spec({.key = "mode",
                                .label = "M",
                                .help = "h",
                                .type = ParamType::Choice,
                                .default_value = std::string("fast"),
                                .choices = {"exact"}}),
                 ParamError);  // default not a choice
    EXPECT_THROW(
        validate_spec(
            {.key = "n", .label = "N", .help = "h", .type = ParamType::Int, .default_value = 1.5}),
        ParamError);  // wrong default type
    EXPECT_THROW(validate_specs({dbl("a", 1, 0, 2), dbl("a", 1, 0, 2)}), ParamError);
}

TEST(ParamSet, DefaultsSetAndTypedGetters)
{
    ParamSet set(
        {dbl("eta", 0.5, 0, 10),
         {.key = "on", .label = "On", .help = "h", .type = ParamType::Bool, .default_value = false},
         {.key = "n",
          .label = "N",
          .help = "h",
          .type = ParamType::Int,
          .default_value = std::int64_t{3},
          .min = 0.0}});
    EXPECT_DOUBLE_EQ(set.get<double>("eta"), 0.5);
    set.set_text("eta", "2.5");
    EXPECT_DOUBLE_EQ(set.get<double>("eta"), 2.5);
    set.set("eta", std::int64_t{4});  // an int is accepted where a double is declared
    EXPECT_DOUBLE_EQ(set.get<double>("eta"), 4.0);
    set.set_text("on", "yes");
    EXPECT_TRUE(set.get<bool>("on"));
    EXPECT_THROW(set.set_text("eta", "11"), ParamError);
    EXPECT_THROW(set.set_text("eta", "abc"), ParamError);
    EXPECT_THROW(set.set_text("n", "1.5"), ParamError);
    EXPECT_THROW(set.set_text("n", "-1"), ParamError);
    EXPECT_THROW(set.set_text("missing", "1"), ParamError);
    EXPECT_THROW(set.get<std::string>("eta"), ParamError);
    EXPECT_EQ(set.values().size(), 3u);
}

TEST(ParamFormat, RoundTripsThroughParse)
{
    const auto spec = dbl("x", 0.1, -1e300, 1e300);
    for (double v : {0.1, -3.25, 1e-300, 123456789.125}) {
        EXPECT_EQ(std::get<double>(parse_param(spec, format_param(v))), v);
    }
    EXPECT_EQ(format_param(true), "true");
    EXPECT_EQ(format_param(std::int64_t{42}), "42");
}

TEST(ComponentInfo, ValidationChecksIdAndKind)
{
    ComponentInfo ok{.id = "metric.distance",
                     .kind = ComponentKind::Metric,
                     .display_name = "D",
                     .description = "d",
                     .version = "1.0"};
    EXPECT_NO_THROW(validate_info(ok));
    EXPECT_EQ(ok.short_name(), "distance");
    auto wrong_prefix = ok;
    wrong_prefix.id = "reader.distance";
    EXPECT_THROW(validate_info(wrong_prefix), ParamError);
    auto upper = ok;
    upper.id = "metric.Distance";
    EXPECT_THROW(validate_info(upper), ParamError);
    ComponentInfo reader{.id = "reader.x",
                         .kind = ComponentKind::Reader,
                         .display_name = "X",
                         .description = "x",
                         .version = "1"};
    EXPECT_THROW(validate_info(reader), ParamError);  // no extensions
}

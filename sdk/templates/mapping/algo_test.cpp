// Tests of template_kind.template_name: the colour of known values, and the contract kit.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <meshdiff/testing.h>

#include "template_name.h"

TEST(TemplateName, ColoursFollowTheThreshold)
{
    const auto out = template_name::map({-1.0, 2.0, std::numeric_limits<double>::quiet_NaN(), 1e40},
                                        0.5, 3.4e10);
    ASSERT_EQ(out.colors.size(), 4u);
    EXPECT_EQ(out.colors[0], template_name::below);
    EXPECT_EQ(out.colors[1], template_name::above);
    EXPECT_EQ(out.colors[2], template_name::undefined);
    EXPECT_EQ(out.colors[3], template_name::overflow);
    EXPECT_EQ(out.legend.size(), 2u);
}

TEST(TemplateName, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

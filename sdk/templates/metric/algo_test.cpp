// Tests of template_kind.template_name: an analytic truth, an identity, and the contract kit.
#include <gtest/gtest.h>

#include <meshdiff/comparison.h>
#include <meshdiff/shapes.h>
#include <meshdiff/testing.h>

#include "template_name.h"

TEST(TemplateName, ConcentricSpheresAreTheirRadiusApart)
{
    const auto inner = meshdiff::shapes::icosphere(1.0, 3);
    const auto outer = meshdiff::shapes::icosphere(1.5, 3);
    meshdiff::Comparison cmp(inner, outer);
    for (double d : template_name::compute(cmp, meshdiff::Progress::none())) {
        // Flat facets lie inside the sphere of radius 1.5: at most 1.5 * (1 - cos) nearer.
        EXPECT_GT(d, 0.45);
        EXPECT_LE(d, 0.5 + 1e-12);
    }
}

TEST(TemplateName, AMeshAgainstItselfIsZero)
{
    const auto m = meshdiff::shapes::icosphere(1.0, 3);
    meshdiff::Comparison cmp(m, m);
    for (double d : template_name::compute(cmp, meshdiff::Progress::none())) {
        EXPECT_NEAR(d, 0.0, 1e-12);
    }
}

TEST(TemplateName, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

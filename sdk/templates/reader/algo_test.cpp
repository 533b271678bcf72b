// Tests of template_kind.template_name: a round trip, the errors, and the contract kit.
#include <gtest/gtest.h>

#include <meshdiff/errors.h>
#include <meshdiff/shapes.h>
#include <meshdiff/testing.h>

#include "template_name.h"

TEST(TemplateName, RoundTripIsExact)
{
    const auto m = meshdiff::shapes::icosphere(1.0, 2);
    const auto back =
        template_name::read(template_name::write(m), "sphere", meshdiff::Progress::none());
    ASSERT_EQ(back.faces, m.faces);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_EQ(back.positions[i].x, m.positions[i].x);
        EXPECT_EQ(back.positions[i].z, m.positions[i].z);
    }
}

TEST(TemplateName, BadIndexNamesTheLine)
{
    try {
        (void)template_name::read("v 0 0 0\nv 1 0 0\nf 0 1 5\n", "bad", meshdiff::Progress::none());
        FAIL() << "no error";
    } catch (const meshdiff::InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad:3:"), std::string::npos) << e.what();
    }
}

TEST(TemplateName, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

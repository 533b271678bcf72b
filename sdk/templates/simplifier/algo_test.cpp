// Tests of template_kind.template_name: the face target on a sphere, and the contract kit.
#include <cmath>

#include <gtest/gtest.h>

#include <meshdiff/shapes.h>
#include <meshdiff/testing.h>

#include "template_name.h"

TEST(TemplateName, ReachesTheFaceTargetNearTheSphere)
{
    const auto sphere = meshdiff::shapes::icosphere(1.0, 4);
    const auto r = template_name::simplify(sphere, 1000, meshdiff::Progress::none());
    EXPECT_LE(r.mesh.n_faces(), 1000u);
    EXPECT_GE(r.mesh.n_faces(), 990u);
    for (const auto& p : r.mesh.positions) {
        EXPECT_NEAR(std::sqrt(dot(p, p)), 1.0, 0.1);  // midpoints stay near the surface
    }
}

TEST(TemplateName, PassesThePluginContract)
{
    meshdiff::testing::expect_plugin_contract(PLUGIN_FILE);
}

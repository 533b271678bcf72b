// SPDX-License-Identifier: MIT
#include "meshdiff/progress.h"

#include <gtest/gtest.h>

#include "meshdiff/errors.h"

using namespace meshdiff;

TEST(Progress, CallbackSeesReportsAndCanCancel)
{
    double last = -1;
    Progress p([&](double f, std::string_view) {
        last = f;
        return f < 0.5;
    });
    EXPECT_TRUE(p.report(0.25, "a"));
    EXPECT_EQ(last, 0.25);
    EXPECT_NO_THROW(p.check(0.3, "b"));
    EXPECT_THROW(p.check(0.75, "c"), Cancelled);
    EXPECT_TRUE(p.cancelled());
}

TEST(Progress, CancelFromOutside)
{
    Progress p;
    EXPECT_TRUE(p.report(0.1, "x"));
    p.cancel();
    EXPECT_FALSE(p.report(0.2, "x"));
    EXPECT_THROW(p.check(0.2, "x"), Cancelled);
    EXPECT_TRUE(Progress::none().report(1, "x"));
}

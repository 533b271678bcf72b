// SPDX-License-Identifier: MIT
// Figure ranges (engine/src/figure_range.cpp) against numbers worked out by hand and numpy's
// percentile rule.
#include "meshdiff/engine/figure_range.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"

using namespace meshdiff;
using namespace meshdiff::engine;

TEST(FigureRange, ClipStopsAtThePooledPercentileAndCountsWhatItClips)
{
    std::vector<double> a, b;
    for (int i = 1; i <= 50; ++i) a.push_back(i);
    for (int i = 51; i <= 100; ++i) b.push_back(i);
    b.push_back(NAN);    // undefined: left out of every range
    b.push_back(1e300);  // overflowed
    const FigureRange r = pooled_range({&a, &b}, parse_range_rule("clip:99"), 3.4e10);
    ASSERT_FALSE(r.empty);
    EXPECT_FALSE(r.is_signed);
    // numpy.percentile(range(1, 101), 99) = 99.01; the minimum stays the pooled minimum.
    EXPECT_DOUBLE_EQ(r.range.lo, 1);
    EXPECT_NEAR(r.range.hi, 99.01, 1e-12);
    EXPECT_EQ(r.above, 1u);  // 100
    EXPECT_EQ(r.below, 0u);
    EXPECT_EQ(r.left_out, 2u);
    EXPECT_EQ(describe_range(r),
              "up to the 99th percentile of the values (1 above it, in the top colour; range "
              "rule `data` for the full range)");

    // One sliver's 1.5e10 among unit values (the demo's Gaussian curvature strip): the range
    // stays near the values instead of running to the sliver.
    std::vector<double> c(1000, 1.0);
    c[7] = 1.5e10;
    c[8] = 2.0;
    const FigureRange s = pooled_range({&c}, parse_range_rule("clip:99"), 3.4e10);
    // The 99th percentile falls on the ones: the range runs to the next value, 2.
    EXPECT_DOUBLE_EQ(s.range.hi, 2.0);
    EXPECT_EQ(s.above, 1u);  // the sliver
    const FigureRange d = pooled_range({&c}, parse_range_rule("data"), 3.4e10);
    EXPECT_DOUBLE_EQ(d.range.hi, 1.5e10);  // the paper's dynamic scaling, one setting away
    EXPECT_EQ(d.above, 0u);
}

TEST(FigureRange, SignedFieldsAreSymmetricAndOtherRulesHoldTheirDefinitions)
{
    std::vector<double> v;
    for (int i = -100; i <= 100; ++i) v.push_back(i);
    const FigureRange c = pooled_range({&v}, parse_range_rule("clip:99"), 3.4e10);
    EXPECT_TRUE(c.is_signed);
    // |v| is 0, 1, 1, 2, 2, ..., 100, 100 (201 values): rank 0.99 · 200 = 198 holds 99.
    EXPECT_NEAR(c.range.hi, 99, 1e-9);
    EXPECT_DOUBLE_EQ(c.range.lo, -c.range.hi);
    EXPECT_EQ(c.above + c.below, 2u);
    const FigureRange p = pooled_range({&v}, parse_range_rule("percentile:5"), 3.4e10);
    EXPECT_NEAR(p.range.lo, -90, 1e-9);  // numpy.percentile(range(-100, 101), 5) = -90
    EXPECT_NEAR(p.range.hi, 90, 1e-9);
    const FigureRange f = pooled_range({&v}, parse_range_rule("fixed:-1,2"), 3.4e10);
    EXPECT_DOUBLE_EQ(f.range.lo, -1);
    EXPECT_DOUBLE_EQ(f.range.hi, 2);
    EXPECT_EQ(f.below, 99u);
    EXPECT_EQ(f.above, 98u);
    std::vector<double> same(5, 3.0), nothing{NAN};
    const FigureRange e = pooled_range({&same}, parse_range_rule("clip:99"), 3.4e10);
    EXPECT_LT(e.range.lo, e.range.hi);  // a constant field still gets a range
    EXPECT_TRUE(pooled_range({&nothing}, parse_range_rule("data"), 3.4e10).empty);
}

TEST(FigureRange, RulesParseAndPrintBack)
{
    for (const char* text : {"clip:99", "clip:95.5", "data", "percentile:1", "fixed:-1,2.5"}) {
        EXPECT_EQ(format_range_rule(parse_range_rule(text)), text);
    }
    for (const char* bad : {"", "clip", "clip:50", "clip:101", "percentile:50", "fixed:2,1",
                            "fixed:1", "fixed:a,b", "max", "data:1"}) {
        EXPECT_THROW(parse_range_rule(bad), ParamError) << bad;
    }
}

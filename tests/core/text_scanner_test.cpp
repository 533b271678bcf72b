// SPDX-License-Identifier: MIT
#include "meshdiff/text_scanner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"

using namespace meshdiff;

TEST(TextScanner, TracksLinesAcrossLineEndStyles)
{
    TextScanner s("a\r\nb\rc\nd # note\n\n e", "f.txt");
    EXPECT_EQ(s.token(), "a");
    EXPECT_EQ(s.token(), "b");
    EXPECT_EQ(s.line(), 2u);
    EXPECT_EQ(s.token(), "c");
    EXPECT_EQ(s.line(), 3u);
    EXPECT_EQ(s.token('#'), "d");
    EXPECT_EQ(s.token('#'), "e");
    EXPECT_EQ(s.line(), 6u);
    EXPECT_TRUE(s.at_end());
}

TEST(TextScanner, NumbersAndErrorsNameFileAndLine)
{
    TextScanner s("1.5 +2 -3e2\nx", "m.off");
    EXPECT_EQ(s.number("x"), 1.5);
    EXPECT_EQ(s.integer("n"), 2);
    EXPECT_EQ(s.number("z"), -300);
    try {
        s.number("a coordinate");
        FAIL();
    } catch (const IOError& e) {
        EXPECT_STREQ(e.what(), "m.off:2: expected a coordinate, found 'x'");
    }
}

TEST(TextScanner, EndOfFileIsReportedAsSuch)
{
    TextScanner s("  \n", "e.off");
    try {
        s.integer("a count");
        FAIL();
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("found end of file"), std::string::npos);
    }
}

TEST(ParseNumbers, EdgeCases)
{
    double d = 0;
    EXPECT_TRUE(parse_double("nan", d));
    EXPECT_TRUE(std::isnan(d));
    EXPECT_TRUE(parse_double("-inf", d));
    EXPECT_TRUE(std::isinf(d));
    EXPECT_TRUE(parse_double("1e400", d));
    EXPECT_TRUE(std::isinf(d));
    EXPECT_TRUE(parse_double("1e-400", d));
    EXPECT_EQ(d, 0.0);
    EXPECT_FALSE(parse_double("1.0x", d));
    EXPECT_FALSE(parse_double("+-1", d));
    EXPECT_FALSE(parse_double("", d));
    std::int64_t i = 0;
    EXPECT_FALSE(parse_int("99999999999999999999", i));
    EXPECT_FALSE(parse_int("1.0", i));
    EXPECT_TRUE(parse_int("-7", i));
    EXPECT_EQ(i, -7);
}

TEST(SafeReserve, NeverExceedsWhatTheBytesHold)
{
    EXPECT_EQ(safe_reserve(1ull << 40, 8, 800), 100u);
    EXPECT_EQ(safe_reserve(10, 8, 800), 10u);
    EXPECT_EQ(safe_reserve(10, 0, 5), 5u);
}

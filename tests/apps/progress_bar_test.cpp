// SPDX-License-Identifier: MIT
// The CLI's progress bar, on a clock the test sets (no ticker thread: the test ticks).
#include "progress_bar.h"

#include <sstream>

#include <gtest/gtest.h>

using meshdiff::cli::ProgressBar;

TEST(ProgressBar, LineShowsStageBarPercentTimeSpentAndLeft)
{
    EXPECT_EQ(ProgressBar::line("distance", 0.5, 0.2, -1),
              "meshdiff: distance [############............]  50%  0 s");
    EXPECT_EQ(ProgressBar::line("distance", 0.5, 2.0, 2.0),
              "meshdiff: distance [############............]  50%  2 s, ~2 s left");
    EXPECT_EQ(ProgressBar::line("reading PLY", 0.25, 60.0, 180.0),
              "meshdiff: reading PLY [######..................]  25%  1 min 0 s, ~3 min 0 s left");
    EXPECT_EQ(ProgressBar::line("x", -1, 9, -1),
              "meshdiff: x [........................]   0%  9 s");
}

TEST(ProgressBar, QuickStagesDoNotShowSilentStagesTickAndTheLineIsCleared)
{
    std::ostringstream out;
    double t = 0;
    {
        ProgressBar bar(
            out, [&] { return t; }, false);
        EXPECT_TRUE(bar(0.0, "load"));
        t = 0.1;
        bar(1.0, "load");  // a stage done in 0.1 s never shows
        bar.tick();
        EXPECT_EQ(out.str(), "");
        bar(0.0, "index");
        t = 0.5;
        bar(0.2, "index");
        t = 0.55;
        bar(0.3, "index");  // within 0.1 s of the last draw: skipped
        t = 1.1;
        bar(0.6, "index");  // 1 s for 60 %: ~0.67 s left, shown as ~1 s
        t = 1.2;
        bar(1.0, "index");
        EXPECT_EQ(out.str(),
                  "\r\033[Kmeshdiff: index [####....................]  20%  0 s"
                  "\r\033[Kmeshdiff: index [##############..........]  60%  1 s, ~1 s left"
                  "\r\033[K");
        out.str("");
        // A stage that reports once, at its start, shows as the ticker ticks, without a guess.
        bar(0.25, "edge curvature of BASE");
        t = 1.3;
        bar.tick();
        EXPECT_EQ(out.str(), "");
        t = 4.2;
        bar.tick();
        EXPECT_EQ(out.str(),
                  "\r\033[Kmeshdiff: edge curvature of BASE [######..................]  25%  3 s");
        out.str("");
        // A step inside it ends; the pass shows again, with its own time.
        bar(0.0, "closest points");
        t = 4.6;
        bar(0.5, "closest points");
        t = 4.8;
        bar(1.0, "closest points");
        t = 5.0;
        bar.tick();
        EXPECT_EQ(out.str(),
                  "\r\033[Kmeshdiff: closest points [############............]  50%  0 s"
                  "\r\033[K"
                  "\r\033[Kmeshdiff: edge curvature of BASE [######..................]  25%  4 s");
        out.str("");
    }
    EXPECT_EQ(out.str(), "\r\033[K");  // the bar's end clears its line
}

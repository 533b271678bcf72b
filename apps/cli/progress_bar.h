// SPDX-License-Identifier: MIT
// The terminal progress bar of the CLI: stage, bar, percent, time spent and time left, on one
// line redrawn in place.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace meshdiff::cli {

//! \brief "meshdiff: STAGE [#####.......]  42%  3 s, ~4 s left" on one terminal line.
//!
//! A stage shows once it has lasted 0.25 s, so quick stages do not flicker. A ticker thread
//! redraws it every 0.1 s, so a stage that reports only at its start (a curvature pass, the
//! spatial index) still shows, with its time running. The time left is extrapolated from the
//! stage's own rate, and shown only while its reports keep coming (the last within 1 s) and it
//! has run 0.5 s. The line is cleared when a stage reaches 100 % and when the bar ends. Copies
//! share one bar (Progress keeps its callback as a std::function); calls come one at a time.
class ProgressBar
{
public:
    //! `now` gives seconds on a steady clock; `ticker` false: no thread (the tests call tick()).
    ProgressBar(std::ostream& out, std::function<double()> now, bool ticker = true);
    //! The Progress callback: never cancels. An empty stage at 1 ends every stage and clears
    //! the line (a command calls `progress.report(1, "")` before it prints its results).
    bool operator()(double fraction, std::string_view stage);
    //! Redraws the line when it is due (the ticker's call).
    void tick();

    //! The line for one state, without the leading "\r\033[K" (for the tests); `left` < 0:
    //! not shown.
    static std::string line(std::string_view stage, double fraction, double elapsed, double left);

private:
    struct State;
    std::shared_ptr<State> state_;
};

}  // namespace meshdiff::cli

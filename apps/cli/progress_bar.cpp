// SPDX-License-Identifier: MIT
#include "progress_bar.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace meshdiff::cli {

namespace {

std::string duration_text(double s)
{
    char text[32];
    const long r = std::lround(std::max(0.0, s));
    if (r < 60) {
        std::snprintf(text, sizeof text, "%ld s", r);
    } else {
        std::snprintf(text, sizeof text, "%ld min %ld s", r / 60, r % 60);
    }
    return text;
}

}  // namespace

struct ProgressBar::State
{
    std::ostream& out;
    std::function<double()> now;
    std::mutex mutex;
    struct Stage
    {
        std::string name;
        double start = 0, fraction = 0, fraction_time = 0;
    };
    //! The stages running, innermost last: a pass reports its name, then a step inside it
    //! ("closest points") reports and ends; the pass shows again until it reports itself.
    std::vector<Stage> stages;
    double last_draw = -1;
    bool shown = false;
    std::thread ticker;
    std::condition_variable wake;
    bool stop = false;

    State(std::ostream& o, std::function<double()> n) : out(o), now(std::move(n)) {}
    ~State()
    {
        if (ticker.joinable()) {
            {
                std::lock_guard lock(mutex);
                stop = true;
            }
            wake.notify_all();
            ticker.join();
        }
        if (shown) {
            out << "\r\033[K" << std::flush;
        }
    }

    //! Draws the line when due; `mutex` held.
    void draw(double t, bool force)
    {
        if (stages.empty()) {
            return;
        }
        const Stage& s = stages.back();
        const double elapsed = t - s.start;
        if (elapsed < 0.25 || (!force && last_draw >= 0 && t - last_draw < 0.1)) {
            return;
        }
        const bool fresh = t - s.fraction_time <= 1.0;
        const double left = fresh && elapsed >= 0.5 && s.fraction >= 0.01 && s.fraction < 1
                                ? (s.fraction_time - s.start) * (1 - s.fraction) / s.fraction -
                                      (t - s.fraction_time)
                                : -1;
        out << "\r\033[K" << ProgressBar::line(s.name, s.fraction, elapsed, left) << std::flush;
        shown = true;
        last_draw = t;
    }
};

ProgressBar::ProgressBar(std::ostream& out, std::function<double()> now, bool ticker)
    : state_(std::make_shared<State>(out, std::move(now)))
{
    if (ticker) {
        State* s = state_.get();  // the State joins the thread before it goes
        s->ticker = std::thread([s] {
            std::unique_lock lock(s->mutex);
            while (!s->stop) {
                s->wake.wait_for(lock, std::chrono::milliseconds(100));
                if (!s->stop) {
                    s->draw(s->now(), false);
                }
            }
        });
    }
}

std::string ProgressBar::line(std::string_view stage, double fraction, double elapsed, double left)
{
    constexpr int width = 24;
    const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
    const int filled = static_cast<int>(f * width);
    std::string s = "meshdiff: ";
    s += stage;
    s += " [";
    s.append(static_cast<std::size_t>(filled), '#');
    s.append(static_cast<std::size_t>(width - filled), '.');
    char pct[16];
    std::snprintf(pct, sizeof pct, "] %3d%%  ", static_cast<int>(f * 100));
    s += pct;
    s += duration_text(elapsed);
    if (left >= 0) {
        s += ", ~" + duration_text(std::max(1.0, left)) + " left";
    }
    return s;
}

bool ProgressBar::operator()(double fraction, std::string_view stage)
{
    State& s = *state_;
    std::lock_guard lock(s.mutex);
    const double t = s.now();
    if (stage.empty() && fraction >= 1) {
        // The command's work is over (ProgressBar::done): whatever still runs, ends.
        s.stages.clear();
        if (s.shown) {
            s.out << "\r\033[K" << std::flush;
            s.shown = false;
        }
        return true;
    }
    // A stage already running: the ones started after it are over.
    auto it = std::find_if(s.stages.rbegin(), s.stages.rend(),
                           [&](const State::Stage& x) { return x.name == stage; });
    if (it != s.stages.rend()) {
        s.stages.erase(it.base(), s.stages.end());
    } else {
        if (s.stages.size() == 8) {
            s.stages.erase(s.stages.begin());
        }
        s.stages.push_back({std::string(stage), t, 0, t});
        s.last_draw = -1;
    }
    if (fraction >= 1) {
        s.stages.pop_back();
        if (s.shown) {
            s.out << "\r\033[K" << std::flush;
            s.shown = false;
        }
        s.last_draw = -1;
        return true;
    }
    s.stages.back().fraction = fraction;
    s.stages.back().fraction_time = t;
    s.draw(t, false);
    return true;
}

void ProgressBar::tick()
{
    State& s = *state_;
    std::lock_guard lock(s.mutex);
    s.draw(s.now(), false);
}

}  // namespace meshdiff::cli

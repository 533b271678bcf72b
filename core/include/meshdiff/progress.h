// SPDX-License-Identifier: MIT
// Progress reporting with cancellation, shared by the CLI (stderr) and the GUI (worker thread).
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string_view>

#include "meshdiff/export.h"

namespace meshdiff {

//! \brief Receives coarse progress from long computations and carries a cancellation request.
//!
//! Algorithms call check() every few thousand elements; it is cheap and thread-safe. The
//! callback, if any, runs on the calling thread, one call at a time (metrics may report from
//! several threads at once), and returns false to request cancellation.
class MESHDIFF_CORE_API Progress
{
public:
    //! \param callback receives (fraction in [0,1], stage name); return false to cancel.
    using Callback = std::function<bool(double fraction, std::string_view stage)>;
    explicit Progress(Callback callback = {});
    virtual ~Progress();

    //! \return false once cancellation was requested (by cancel() or by the callback).
    bool report(double fraction, std::string_view stage);
    //! report(), then \throw Cancelled when cancellation was requested.
    void check(double fraction, std::string_view stage);
    //! Requests cancellation; safe from any thread.
    void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

    //! A Progress that ignores reports and never cancels.
    static Progress& none();

private:
    Callback callback_;
    std::mutex callback_mutex_;  //!< one callback call at a time
    std::atomic<bool> cancelled_{false};
};

}  // namespace meshdiff

// SPDX-License-Identifier: MIT
// Long engine calls from Python: the work runs on its own thread without the GIL while the
// calling thread waits, and every 50 ms takes the GIL back to pass progress to the user's
// callable and to look for a pending signal. Ctrl-C (KeyboardInterrupt) and a callable that
// returns False both cancel through the engine's Progress; nothing is returned then.
#pragma once

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include <pybind11/pybind11.h>

#include "meshdiff/errors.h"
#include "meshdiff/progress.h"

namespace meshdiff::python {

//! Emits the warning lines the engine reported since the last call as Python warnings
//! (meshdiff.MeshWarning). Called with the GIL held.
void flush_warnings();

//! \brief Runs `fn(progress)` off the GIL and returns its result.
//! \param progress_cb None or a callable (fraction, message); False cancels.
//! \throw pybind11::error_already_set for KeyboardInterrupt or an exception of the callable;
//!        Cancelled when the callable asked to stop; whatever fn throws otherwise.
template <class Fn>
auto long_call(const pybind11::object& progress_cb, Fn&& fn)
    -> decltype(fn(std::declval<Progress&>()))
{
    namespace py = pybind11;
    using Result = decltype(fn(std::declval<Progress&>()));
    struct State
    {
        std::mutex mutex;
        std::condition_variable cv;
        bool done = false, fresh = false;
        double fraction = 0;
        std::string stage;
    } state;
    Progress progress([&state](double fraction, std::string_view stage) {
        std::lock_guard lock(state.mutex);
        state.fraction = fraction;
        state.stage = stage;
        state.fresh = true;
        return true;
    });
    std::optional<Result> result;
    std::exception_ptr error;
    std::thread worker([&] {
        try {
            result.emplace(fn(progress));
        } catch (...) {
            error = std::current_exception();
        }
        {
            std::lock_guard lock(state.mutex);
            state.done = true;
        }
        state.cv.notify_all();
    });
    std::optional<py::error_already_set> python_error;  // KeyboardInterrupt or the callable's
    bool asked_to_stop = false;
    for (bool finished = false; !finished;) {
        double fraction = 0;
        std::string stage;
        bool fresh = false;
        {
            py::gil_scoped_release release;
            std::unique_lock lock(state.mutex);
            state.cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return state.done; });
            finished = state.done;
            fresh = std::exchange(state.fresh, false);
            fraction = state.fraction;
            stage = state.stage;
        }
        flush_warnings();
        if (python_error || asked_to_stop) {
            continue;
        }
        if (PyErr_CheckSignals() != 0) {
            python_error.emplace();  // fetches (and clears) the KeyboardInterrupt
            progress.cancel();
            continue;
        }
        if (fresh && !progress_cb.is_none()) {
            try {
                const py::object r = progress_cb(fraction, stage);
                if (!r.is_none() && !r.cast<bool>()) {
                    asked_to_stop = true;
                    progress.cancel();
                }
            } catch (py::error_already_set& e) {
                python_error.emplace(std::move(e));
                progress.cancel();
            }
        }
    }
    worker.join();
    flush_warnings();
    if (python_error) {
        throw std::move(*python_error);
    }
    if (asked_to_stop) {
        throw Cancelled("cancelled by the progress callable");
    }
    if (error) {
        std::rethrow_exception(error);
    }
    return std::move(*result);
}

}  // namespace meshdiff::python

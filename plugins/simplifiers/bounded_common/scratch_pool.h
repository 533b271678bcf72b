// SPDX-License-Identifier: MIT
// Working memory lent to the threads of a parallel loop (jade's evaluations, envelope's checks).
#pragma once

#include <memory>
#include <mutex>
#include <vector>

namespace meshdiff::bounded {

//! \brief Objects lent to the threads of a parallel loop, one per running thread: take() at the
//! start of a range, give_back() at its end. One per thread, not one per item, so a batch of 64
//! envelope checks holds two 35 KiB projection scratches instead of 64 (measured: no faster and
//! no slower). Not thread_local: LeakSanitizer's exit check crashed on the dynamic TLS of a
//! plugin.
template <class T>
class ScratchPool
{
public:
    std::unique_ptr<T> take()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (free_.empty())
            return std::make_unique<T>();
        std::unique_ptr<T> s = std::move(free_.back());
        free_.pop_back();
        return s;
    }
    void give_back(std::unique_ptr<T> s)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        free_.push_back(std::move(s));
    }

private:
    std::mutex mutex_;
    std::vector<std::unique_ptr<T>> free_;
};

}  // namespace meshdiff::bounded

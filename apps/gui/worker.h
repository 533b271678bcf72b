// SPDX-License-Identifier: MIT
// The GUI's one worker thread: a job runs there with a Progress the UI thread reads and cancels
// (the Cancel button), and hands back a closure the UI thread applies when it ends.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include "meshdiff/errors.h"
#include "meshdiff/progress.h"

namespace meshdiff::gui {

//! The worker thread and what it shares with the UI thread.
class Worker
{
public:
    //! The work runs on the worker thread and returns what the UI thread applies once it ends.
    using Work = std::function<std::function<void()>(Progress&)>;
    //! The error text of a job that ended by Cancel (a status, not an error).
    static constexpr const char* cancelled_text =
        "\x01"
        "cancelled";

    //! A job still running when the window closes is cancelled, then waited for.
    ~Worker()
    {
        cancel();
        join();
    }
    bool busy() const { return running_.load(); }
    void start(std::string name, Work work)
    {
        join();
        name_ = std::move(name);
        {
            std::lock_guard lock(mutex_);
            fraction_ = 0;
            stage_ = "starting";
            finish_ = nullptr;
            error_.clear();
        }
        progress_ = std::make_unique<Progress>([this](double f, std::string_view stage) {
            std::lock_guard lock(mutex_);
            fraction_ = f;
            stage_ = std::string(stage);
            return true;
        });
        running_ = true;
        thread_ = std::thread([this, work = std::move(work)] {
            std::function<void()> finish;
            std::string error;
            try {
                finish = work(*progress_);
            } catch (const Cancelled&) {
                error = cancelled_text;
            } catch (const std::exception& e) {
                error = e.what();
            }
            std::lock_guard lock(mutex_);
            finish_ = std::move(finish);
            error_ = std::move(error);
            running_ = false;
        });
    }
    void cancel()
    {
        if (progress_) {
            progress_->cancel();
        }
    }
    //! On the UI thread: once the work ended, its result closure and error (then forgets them).
    bool collect(std::function<void()>& finish, std::string& error)
    {
        if (running_ || !thread_.joinable()) {
            return false;
        }
        join();
        std::lock_guard lock(mutex_);
        finish = std::move(finish_);
        error = std::move(error_);
        finish_ = nullptr;
        return true;
    }
    std::pair<double, std::string> state()
    {
        std::lock_guard lock(mutex_);
        return {fraction_, stage_};
    }
    const std::string& name() const { return name_; }

private:
    void join()
    {
        if (thread_.joinable()) {
            thread_.join();
        }
    }
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::unique_ptr<Progress> progress_;
    std::mutex mutex_;
    double fraction_ = 0;
    std::string stage_, name_, error_;
    std::function<void()> finish_;
};

}  // namespace meshdiff::gui

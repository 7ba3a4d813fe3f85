#include "forces/helper_thread.h"

#include <utility>

namespace shipmotion {

HelperThread::HelperThread() : thread_([this] { run(); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void HelperThread::post(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
    ++posted_;
    open_.store(posted_);
  }
  wake_.notify_one();
}

void HelperThread::finish() {
  std::uint64_t open = posted_;
  if (open_.compare_exchange_strong(open, 0)) {
    job_();
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return done_ >= posted_; });
}

void HelperThread::run() {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t generation;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || posted_ > seen; });
      if (stop_) return;
      generation = seen = posted_;
    }
    std::uint64_t open = generation;
    if (!open_.compare_exchange_strong(open, 0)) continue;  // the caller took it
    job_();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = generation;
    }
    done_cv_.notify_all();
  }
}

}  // namespace shipmotion

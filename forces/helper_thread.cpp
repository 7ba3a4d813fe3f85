#include "forces/helper_thread.h"

#include <utility>

namespace shipmotion {
namespace {

// true once `ready()` holds, false after HelperThread::kSpin of polling it
template <typename Ready>
bool spinUntil(Ready ready) {
  const auto end = std::chrono::steady_clock::now() + HelperThread::kSpin;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    if (std::chrono::steady_clock::now() > end) return false;
  }
}

}  // namespace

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
  const std::uint64_t mine = posted_;
  std::uint64_t open = mine;
  if (open_.compare_exchange_strong(open, 0)) {
    job_();
    return;
  }
  if (spinUntil([&] { return finished_.load(std::memory_order_acquire) >= mine; })) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return done_ >= posted_; });
}

void HelperThread::run() {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t generation;
    spinUntil([&] { return open_.load(std::memory_order_acquire) > seen; });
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
      finished_.store(generation, std::memory_order_release);
    }
    done_cv_.notify_all();
  }
}

}  // namespace shipmotion

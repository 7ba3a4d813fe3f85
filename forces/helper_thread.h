// A persistent second thread that shares one job at a time with its caller (the
// Froude-Krylov load's chunks of the triangles, wave_load.cpp): the caller posts the
// job, does its own part, then finish() runs the job itself if the helper has not taken it
// yet, else waits for the helper. A helper that the machine does not schedule in time
// therefore never delays the caller. One caller at a time (the owner serialises them).
// Both sides spin for up to kSpin before they sleep on a condition variable: a job and its
// end are then seen within a microsecond instead of a futex wake-up (tens of microseconds on
// a virtual machine), which matters when a job takes half a millisecond.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace shipmotion {

class HelperThread {
 public:
  static constexpr std::chrono::microseconds kSpin{100};

  HelperThread();
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // hands `job` to the helper; it must stay valid until finish() returns
  void post(std::function<void()> job);
  // the posted job done: here, if the helper has not taken it yet, else by the helper
  void finish();

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable wake_, done_cv_;
  std::function<void()> job_;               // the posted job (written under mutex_, before open_)
  std::uint64_t posted_ = 0;                // generation of the last job posted (under mutex_)
  std::uint64_t done_ = 0;                  // of the last job the helper finished (under mutex_)
  std::atomic<std::uint64_t> finished_{0};  // done_, for the caller's spin
  std::atomic<std::uint64_t> open_{0};      // the posted generation until one thread takes it
  bool stop_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace shipmotion

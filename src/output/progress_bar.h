// A progress bar on stderr for long runs: drawn only when stderr is a terminal and only
// once the run has taken longer than a delay (2 s), redrawn at most 10 times a second.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace shipmotion {

class ProgressBar {
 public:
  // total: the value update() reaches at the end (e.g. the simulated duration in s).
  // enabled = false draws nothing (use stderrIsTerminal() for the default).
  ProgressBar(std::string label, double total, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // thread safe.
  void update(double done);
  // clears the line; called by the destructor too.
  void finish();

  static bool stderrIsTerminal();

 private:
  std::string label_;
  double total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

}  // namespace shipmotion

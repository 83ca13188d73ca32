#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace wfsim::render {

// A one-line terminal progress bar (frames done, rate, time left), redrawn at most ten times a
// second. Does nothing when disabled, so callers pass "stderr is a terminal".
class ProgressBar {
 public:
  ProgressBar(long long total, bool enabled, std::FILE* out = stderr);
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(long long done);
  void finish();

  // The line for `done` of `total` after `seconds`, without the carriage return.
  static std::string line(long long done, long long total, double seconds, int barWidth = 30);

 private:
  long long total_;
  bool enabled_;
  std::FILE* out_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace wfsim::render

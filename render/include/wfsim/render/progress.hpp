#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace wfsim::render {

// A one-line terminal progress bar (frames done, rate, time left), redrawn at most ten times a
// second, when enabled (callers pass "stderr is a terminal"). Otherwise, with logEvery >= 0, one
// log line every logEvery seconds (CI logs, files), as `bench` does; else nothing.
class ProgressBar {
 public:
  ProgressBar(long long total, bool enabled, std::FILE* out = stderr, double logEvery = -1.0);
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(long long done);
  void finish();

  // The line for `done` of `total` after `seconds`, without the carriage return.
  static std::string line(long long done, long long total, double seconds, int barWidth = 30);
  // The log line for `done` of `total` after `seconds`.
  static std::string logLine(long long done, long long total, double seconds);

 private:
  long long total_;
  bool enabled_;
  std::FILE* out_;
  double logEvery_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace wfsim::render

#pragma once

// Progress of a sweep on standard error: a bar with the ETA on a terminal, one log line per run
// otherwise (CI logs, files). Not thread-safe: the caller holds its lock.

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

#include "bench_csv.hpp"

namespace wfsim::bench {

class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, bool terminal);
  // One run finished: its rows (one per execution case; the plan is the same in each).
  void finished(const std::vector<Row>& rows);
  // Ends the bar's line on a terminal.
  void close();

  static std::string formatDuration(double seconds);

 private:
  void drawBar(bool force);

  std::ostream& out_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t solved_ = 0;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace wfsim::bench

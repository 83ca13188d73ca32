#include "bench_progress.hpp"

#include <cmath>
#include <cstdio>

namespace wfsim::bench {

namespace {

constexpr int kBarWidth = 30;
// Redrawing faster than this only costs terminal time.
constexpr auto kRedrawPeriod = std::chrono::milliseconds(100);

}  // namespace

Progress::Progress(std::ostream& out, std::size_t total, bool terminal)
    : out_(out),
      total_(total),
      terminal_(terminal),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

std::string Progress::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  const long long s = std::llround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", s);
  }
  return buf;
}

void Progress::finished(const std::vector<Row>& rows) {
  const Row& row = rows.front();
  ++done_;
  if (row.solved) ++solved_;
  if (terminal_) {
    drawBar(done_ == total_);
    return;
  }
  char runtime[32];
  std::snprintf(runtime, sizeof runtime, "%.3f ms", row.runtime * 1e3);
  out_ << "bench: [" << done_ << "/" << total_ << "] ";
  if (row.key.scen.empty()) {
    out_ << row.key.map << " " << row.key.agents << " agents seed " << row.key.seed;
  } else {
    out_ << row.key.scen << " " << row.key.agents << " agents";
  }
  out_ << " " << row.key.algorithm << ": " << (row.solved ? "solved" : "unsolved") << " in "
       << runtime;
  if (!row.verdict.empty()) out_ << ", " << row.verdict;
  std::string contacts;  // per row, "0/12" over the cases
  for (const Row& r : rows) {
    if (!r.robotContacts) continue;
    contacts += (contacts.empty() ? "" : "/") + std::to_string(*r.robotContacts + *r.wallContacts);
  }
  if (!contacts.empty()) out_ << ", " << contacts << " contacts";
  if (!row.message.empty()) out_ << " (" << row.message << ")";
  out_ << "\n";
  out_.flush();
}

void Progress::drawBar(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - lastDraw_ < kRedrawPeriod) return;
  lastDraw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const double eta =
      done_ ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : -1.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  char line[160];
  std::snprintf(line, sizeof line, "\rbench [%s] %zu/%zu %3.0f%%  %zu solved  elapsed %s  ETA %s ",
                bar.c_str(), done_, total_, fraction * 100.0, solved_,
                formatDuration(elapsed).c_str(), formatDuration(eta).c_str());
  out_ << line << "\x1b[K";
  out_.flush();
}

void Progress::close() {
  if (terminal_ && drawn_) out_ << "\n";
  out_.flush();
}

}  // namespace wfsim::bench

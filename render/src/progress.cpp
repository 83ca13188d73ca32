#include "wfsim/render/progress.hpp"

#include <algorithm>
#include <cmath>

namespace wfsim::render {
namespace {

std::string clock(double seconds) {
  const long long s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(long long total, bool enabled, std::FILE* out, double logEvery)
    : total_(std::max(1LL, total)), enabled_(enabled), out_(out), logEvery_(logEvery) {
  start_ = lastDraw_ = std::chrono::steady_clock::now();
}

ProgressBar::~ProgressBar() {
  finish();
}

std::string ProgressBar::line(long long done, long long total, double seconds, int barWidth) {
  total = std::max(1LL, total);
  done = std::clamp(done, 0LL, total);
  const int filled = static_cast<int>(barWidth * done / total);
  std::string bar(filled, '#');
  bar.append(barWidth - filled, '.');
  const double rate = seconds > 0.0 ? done / seconds : 0.0;
  const std::string left = rate > 0.0 ? clock((total - done) / rate) : "?";
  char text[160];
  std::snprintf(text, sizeof text, "[%s] %lld/%lld frames  %.1f fps  %s left", bar.c_str(), done,
                total, rate, left.c_str());
  return text;
}

std::string ProgressBar::logLine(long long done, long long total, double seconds) {
  total = std::max(1LL, total);
  done = std::clamp(done, 0LL, total);
  const double rate = seconds > 0.0 ? done / seconds : 0.0;
  const std::string left = rate > 0.0 ? clock((total - done) / rate) : "?";
  char text[160];
  std::snprintf(text, sizeof text, "render: %lld/%lld frames (%.0f%%), %.1f fps, %s left", done,
                total, 100.0 * done / total, rate, left.c_str());
  return text;
}

void ProgressBar::update(long long done) {
  const auto now = std::chrono::steady_clock::now();
  if (!enabled_) {
    if (logEvery_ < 0.0 || done >= total_) return;
    if (std::chrono::duration<double>(now - lastDraw_).count() < logEvery_) return;
    lastDraw_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    std::fprintf(out_, "%s\n", logLine(done, total_, seconds).c_str());
    std::fflush(out_);
    return;
  }
  if (done < total_ && drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  std::fprintf(out_, "\r%s\x1b[K", line(done, total_, seconds).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fputc('\n', out_);
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace wfsim::render

#include "wfsim/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "async_writer.hpp"
#include "video_encoder.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/render/frame_renderer.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/png_io.hpp"
#include "wfsim/render/progress.hpp"

namespace wfsim::render {
namespace {

constexpr long long kMaxFrames = 1000000;
constexpr double kMinFps = 1e-3;
constexpr double kMaxFps = 1e3;
constexpr double kLogEvery = 5.0;  // seconds between progress log lines off a terminal

double endOf(const Plan& plan, const RenderOptions& o) {
  return o.to < 0.0 ? planEndTime(plan) : o.to;
}

}  // namespace

namespace {

// frame_NNNNNN.png, as the folder sink names them.
bool isFrameName(const std::string& f) {
  return f.size() == 16 && f.compare(0, 6, "frame_") == 0 && f.compare(12, 4, ".png") == 0 &&
         std::all_of(f.begin() + 6, f.begin() + 12, [](char c) { return c >= '0' && c <= '9'; });
}

void startFrameFolder(const std::filesystem::path& out, long long frames) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(out, ec)) {
    if (isFrameName(entry.path().filename().string())) stale.push_back(entry.path());
  }
  for (const auto& f : stale) {
    if (!std::filesystem::remove(f, ec) && ec)
      throw InputError(f.string(), "cannot remove an earlier render's frame: " + ec.message());
  }
  std::ofstream marker(out / kIncompleteMarker, std::ios::trunc);
  marker << "wfsim render: the frames in this folder are incomplete (" << frames
         << " are to come); this file is removed when the last one is written\n";
  if (!marker) throw InputError(out.string(), "cannot write in the folder");
}

}  // namespace

bool isFrameFolder(const std::filesystem::path& out) {
  const std::string s = out.string();
  std::error_code ec;
  return (!s.empty() && s.back() == '/') || std::filesystem::is_directory(out, ec);
}

long long frameCount(const Plan& plan, const RenderOptions& o) {
  // What ffmpeg's mp4 takes (at 1e-6 its frame durations overflow); one range for frames too.
  if (!(o.fps >= kMinFps && o.fps <= kMaxFps)) {
    throw InputError("--fps", "must lie in [0.001, 1000] frames per second");
  }
  if (!(o.speed > 0.0) || !std::isfinite(o.speed)) throw InputError("--speed", "must be positive");
  if (!(o.from >= 0.0) || !std::isfinite(o.from)) throw InputError("--from", "must be >= 0");
  const double to = endOf(plan, o);
  if (!std::isfinite(to)) throw InputError("--to", "must be finite");
  if (to < o.from) throw InputError("--from", "is after the end time " + std::to_string(to));
  // A small slack, so a range that is a whole number of frame steps keeps its last frame.
  const double steps = std::floor((to - o.from) * o.fps / o.speed + 1e-9);
  if (steps + 1 > kMaxFrames) {
    throw InputError("--fps", "would give more than a million frames; raise --speed");
  }
  return static_cast<long long>(steps) + 1;
}

double speedForLength(const Plan& plan, const RenderOptions& o, double videoSeconds) {
  const double span = endOf(plan, o) - o.from;
  if (!(span > 0.0) || !std::isfinite(span) || !(videoSeconds > 0.0)) return 1.0;
  const double exact = span / videoSeconds;
  if (exact <= 1.0) return 1.0;
  const double unit = std::pow(10.0, std::floor(std::log10(exact)) - 1.0);
  return std::max(1.0, std::round(exact / unit) * unit);
}

std::string durationText(double seconds) {
  char text[64];
  if (!(seconds < 60.0)) {
    const long long whole = std::llround(seconds);
    const long long h = whole / 3600, min = whole / 60 % 60, s = whole % 60;
    if (h > 0) {
      std::snprintf(text, sizeof text, "%lld h %lld min", h, min);
    } else {
      std::snprintf(text, sizeof text, "%lld min %lld s", min, s);
    }
  } else {
    std::snprintf(text, sizeof text, "%.3g s", seconds);
  }
  return text;
}

void renderStill(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                 double t, const RenderOptions& options, const std::filesystem::path& png) {
  if (!std::isfinite(t)) throw InputError("--at", "must be a finite time");
  FrameRenderer renderer(scenario, plan, contacts, options.width, options.height, options.view);
  if (options.tasks) renderer.setTaskLog(*options.tasks);
  writePng(png, renderer.render(t), renderer.width(), renderer.height());
}

RenderSummary renderVideo(const Scenario& scenario, const Plan& plan,
                          const sim::SimResult* contacts, const RenderOptions& options,
                          const std::filesystem::path& out) {
  const long long frames = frameCount(plan, options);
  const bool folder = isFrameFolder(out);
  if (!folder && out.extension() != ".mp4" && outputTarget(out).kind != OutputKind::kStream) {
    throw InputError(out.string(), "a video is OUT.mp4 or a folder DIR/ of PNG frames");
  }
  // H.264 in yuv420p needs even sizes.
  const int width = folder ? options.width : options.width & ~1;
  const int height = folder ? options.height : options.height & ~1;
  const auto start = std::chrono::steady_clock::now();
  FrameRenderer renderer(scenario, plan, contacts, width, height, options.view);
  if (options.tasks) renderer.setTaskLog(*options.tasks);
  std::unique_ptr<VideoEncoder> encoder;
  AsyncFrameWriter::Sink sink;
  if (folder) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw InputError(out.string(), "cannot create the folder: " + ec.message());
    // An earlier render's frames would mix with these (a shorter run would keep its tail), and
    // until the last frame is written the folder says it is incomplete: the marker stays when
    // the render is interrupted.
    startFrameFolder(out, frames);
    sink = [out, width, height, k = 0LL](const std::uint8_t* pixels) mutable {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06lld.png", k++);
      writePng(out / name, pixels, width, height, /*fast=*/true);
    };
  } else {
    encoder = std::make_unique<VideoEncoder>(out, width, height, options.fps);
    sink = [&encoder](const std::uint8_t* pixels) { encoder->write(pixels); };
  }
  // Destroyed before the encoder: an early exit stops the writer thread, then ffmpeg.
  AsyncFrameWriter writer(static_cast<std::size_t>(width) * height * 4, std::move(sink));
  ProgressBar bar(frames, options.progress, stderr, options.progressLog ? kLogEvery : -1.0);
  for (long long k = 0; k < frames; ++k) {
    const double t = options.from + static_cast<double>(k) * options.speed / options.fps;
    writer.put(renderer.render(t));
    bar.update(k + 1);
  }
  writer.finish();
  if (encoder) encoder->finish();
  if (folder) std::filesystem::remove(out / kIncompleteMarker);
  bar.finish();
  RenderSummary summary;
  summary.frames = frames;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace wfsim::render

#pragma once

// Offscreen rendering of an execution: PNG stills, PNG frame folders and mp4 video.

#include <filesystem>
#include <string>

#include "wfsim/lifelong.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/render/view.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::render {

struct RenderOptions {
  int width = 1280;  // rounded down to even for video
  int height = 720;
  double fps = 30.0;
  double speed = 1.0;        // simulated seconds per video second
  double from = 0.0;         // first frame's time
  double to = -1.0;          // last frame's time at most; negative: the plan's end
  bool progress = false;     // draw a progress bar on stderr (pass "stderr is a terminal")
  bool progressLog = false;  // otherwise a log line on stderr every few seconds
  ViewOptions view;          // --zoom, --follow
  // A lifelong run's task log, drawn when set (FrameRenderer::setTaskLog); must outlive the call.
  const std::vector<TaskRecord>* tasks = nullptr;
};

struct RenderSummary {
  long long frames = 0;
  double seconds = 0.0;  // wall time, rendering and encoding together
  double fps() const { return seconds > 0.0 ? static_cast<double>(frames) / seconds : 0.0; }
};

// The frame times: from, from + speed / fps, ... up to `to` (the plan's end when negative).
// Throws InputError on a bad range, rate or speed.
long long frameCount(const Plan& plan, const RenderOptions& options);

// The --speed that makes the video of [from, to] (the plan's end when to < 0) last about
// `videoSeconds`: two significant digits, and at least 1 (a video is never slower than the run).
double speedForLength(const Plan& plan, const RenderOptions& options, double videoSeconds);

// "1 h 2 min", "4 min 20 s", "12.5 s": a video's length as a user reads it.
std::string durationText(double seconds);

// One frame at time t as a PNG. The schedule must be in scenario order; contacts may be null.
void renderStill(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                 double t, const RenderOptions& options, const std::filesystem::path& png);

// A video: an mp4 through ffmpeg (libx264, yuv420p) when `out` ends in .mp4 or is a device, a
// FIFO or "-", or PNG frames frame_000000.png, ... when `out` is a folder (ends with '/' or exists
// as one; created if needed). The mp4 file is written to a temporary file and renamed on success;
// a stream gets a fragmented mp4. Throws ToolError(..., kExitMissingTool) when ffmpeg is not on
// PATH, InputError on bad options.
RenderSummary renderVideo(const Scenario& scenario, const Plan& plan,
                          const sim::SimResult* contacts, const RenderOptions& options,
                          const std::filesystem::path& out);

// True when `out` names a folder of PNG frames rather than a video file.
bool isFrameFolder(const std::filesystem::path& out);

// A frames folder holds this file from the start of a render to its last frame: a folder that
// still has it is incomplete (an interrupted or failed render). The earlier render's frames are
// removed when a render starts.
inline constexpr const char* kIncompleteMarker = "INCOMPLETE";

}  // namespace wfsim::render

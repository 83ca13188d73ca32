#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/png_io.hpp"
#include "wfsim/render/renderer.hpp"

namespace wfsim::render {
namespace {

bool haveTool(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// ffprobe's key=value report on the first video stream, frames counted by decoding.
std::map<std::string, std::string> probe(const std::filesystem::path& file) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,pix_fmt,codec_name,nb_read_frames "
      "-of default=noprint_wrappers=1 '" +
      file.string() + "' 2>&1";
  std::map<std::string, std::string> out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return out;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  ::pclose(pipe);
  return out;
}

TEST(Video, FrameCountCoversTheRange) {
  const Plan p = testing::smallPlan();  // ends at t = 7
  RenderOptions o;
  o.fps = 10;
  EXPECT_EQ(frameCount(p, o), 71);
  o.speed = 2.0;
  EXPECT_EQ(frameCount(p, o), 36);
  o.from = 1.0;
  o.to = 2.0;
  EXPECT_EQ(frameCount(p, o), 6);
  o.to = 0.5;
  EXPECT_THROW(frameCount(p, o), InputError);
  o.to = -1.0;
  o.fps = 0.0;
  EXPECT_THROW(frameCount(p, o), InputError);
}

// The speed for a video of about a minute: two significant digits, never below 1; and the
// length as a user reads it.
TEST(Video, SpeedForALengthAndTheLengthInWords) {
  Plan p = testing::smallPlan();  // ends at t = 7
  RenderOptions o;
  EXPECT_EQ(speedForLength(p, o, 60.0), 1.0);  // 7 s of run: slower than the run would be
  p.schedule[0].trajectory.points.back().t = 322.493;
  EXPECT_NEAR(speedForLength(p, o, 60.0), 5.4, 1e-12);
  p.schedule[0].trajectory.points.back().t = 2108.0;
  EXPECT_NEAR(speedForLength(p, o, 60.0), 35.0, 1e-12);
  o.from = 2000.0;
  EXPECT_NEAR(speedForLength(p, o, 60.0), 1.8, 1e-12);
  p.schedule[0].trajectory.points.back().t = 123456.0;
  o.from = 0.0;
  EXPECT_NEAR(speedForLength(p, o, 60.0), 2100.0, 1e-9);
  EXPECT_EQ(durationText(2.0333), "2.03 s");
  EXPECT_EQ(durationText(59.7), "59.7 s");
  EXPECT_EQ(durationText(81.0), "1 min 21 s");
  EXPECT_EQ(durationText(2108.0), "35 min 8 s");
  EXPECT_EQ(durationText(7300.0), "2 h 1 min");
}

TEST(Video, Mp4HasTheFrameCountAndEvenSize) {
  if (!haveTool("ffmpeg") || !haveTool("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  RenderOptions o;
  o.width = 321;  // rounded down to even for yuv420p
  o.height = 181;
  o.fps = 10;
  o.to = 2.0;
  testing::TempDir dir;
  const RenderSummary r = renderVideo(s, p, nullptr, o, dir / "out.mp4");
  EXPECT_EQ(r.frames, 21);
  const auto info = probe(dir / "out.mp4");
  EXPECT_EQ(info.count("codec_name") ? info.at("codec_name") : "", "h264");
  EXPECT_EQ(info.count("width") ? info.at("width") : "", "320");
  EXPECT_EQ(info.count("height") ? info.at("height") : "", "180");
  EXPECT_EQ(info.count("pix_fmt") ? info.at("pix_fmt") : "", "yuv420p");
  EXPECT_EQ(info.count("nb_read_frames") ? info.at("nb_read_frames") : "", "21");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);  // the temporary was renamed, nothing else left
}

// Small frames, 4 a second from t = 6.
RenderOptions folderOptions() {
  RenderOptions o;
  o.width = 161;
  o.height = 101;
  o.fps = 4;
  o.from = 6.0;
  return o;
}

TEST(Video, FolderGetsOnePngPerFrame) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  const RenderOptions o = folderOptions();
  testing::TempDir dir;
  const RenderSummary r = renderVideo(s, p, nullptr, o, (dir / "frames").string() + "/");
  EXPECT_EQ(r.frames, 5);  // 6.0, 6.25, ..., 7.0
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "frames")) {
    ++files;
  }
  EXPECT_EQ(files, 5);
  const Image last = readPng(dir / "frames" / "frame_000004.png");
  EXPECT_EQ(last.width, 161);
  EXPECT_EQ(last.height, 101);
}

// Issue 33, 6: rendering into a folder of an earlier, longer render left its last frames in it;
// the folder says it is incomplete until the last frame is written (an interrupted render leaves
// the mark: Hardening.InterruptedFramesRenderIsMarkedIncomplete).
TEST(Video, FolderDropsAnEarlierRendersFramesAndIsMarkedUntilComplete) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  RenderOptions o = folderOptions();
  testing::TempDir dir;
  const auto frames = dir / "frames";
  std::filesystem::create_directories(frames);
  for (const char* f : {"frame_000004.png", "frame_000009.png", "notes.txt"})
    testing::writeText(frames / f, "an earlier run's");
  testing::writeText(frames / kIncompleteMarker, "an interrupted run's");
  o.to = 6.5;
  EXPECT_EQ(renderVideo(s, p, nullptr, o, frames).frames, 3);
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(frames))
    names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"frame_000000.png", "frame_000001.png",
                                          "frame_000002.png", "notes.txt"}));
}

TEST(Video, OtherOutputNamesAreRefused) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  testing::TempDir dir;
  EXPECT_THROW(renderVideo(s, p, nullptr, RenderOptions{}, dir / "out.avi"), InputError);
  EXPECT_THROW(renderVideo(s, p, nullptr, RenderOptions{}, dir / "no" / "out.mp4"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace wfsim::render

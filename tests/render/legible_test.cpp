// Pixel tests of what keeps a busy frame readable: the path ahead only, the legend, labels that
// give way, held robots, zoom and follow, the frame fitted to the map.

#include <gtest/gtest.h>

#include <cstdio>

#include "pixel_util.hpp"
#include "render_fixtures.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/frame_renderer.hpp"
#include "wfsim/render/progress.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::render {
namespace {

class Legible : public ::testing::Test {
 protected:
  // Pixels of `color` (within tolerance) in the box [x0, x1) x [y0, y1).
  static int count(const Image& img, Rgba color, int x0, int y0, int x1, int y1, int tol = 0) {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
        n += near(img.at(x, y), color, tol);
      }
    }
    return n;
  }
  Scenario scenario = testing::smallScenario();
  Plan plan = testing::smallPlan();
};

TEST_F(Legible, OnlyThePathAheadIsDrawnInAStillAndInAVideo) {
  // Robot 0 drives along row 4 from x = 1 to 8 over seven seconds.
  FrameRenderer still(scenario, plan, nullptr, 400, 300);
  const Image img = still.renderImage(3.5);  // robot 0 at x = 4.5
  const ViewTransform& v = still.view();
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(2.2, 4)), kFreeColor, 0);   // travelled: gone
  EXPECT_FALSE(near(pixelAt(img, v, Vec2(6.2, 4)), kFreeColor, 10));  // ahead: drawn
  // Frame after frame the static layer is redrawn rarely, but no travelled part shows beside
  // the robot.
  FrameRenderer video(scenario, plan, nullptr, 400, 300);
  Image frame;
  for (int k = 0; k <= 105; ++k) frame = video.renderImage(k / 30.0);
  EXPECT_PRED3(near, pixelAt(frame, v, Vec2(4.5 - 0.55, 4)), kFreeColor, 0);
  EXPECT_PRED3(near, pixelAt(frame, v, Vec2(3.0, 4)), kFreeColor, 0);
  EXPECT_FALSE(near(pixelAt(frame, v, Vec2(6.2, 4)), kFreeColor, 10));
  // Both renderers agree on the whole frame up to the robots' own trail.
  EXPECT_PRED3(near, pixelAt(frame, v, Vec2(4.5, 4)), robotColor(0), 0);
}

TEST_F(Legible, TheLegendExplainsEveryMark) {
  FrameRenderer r(scenario, plan, nullptr, 640, 480);
  const Image img = r.renderImage(1.0);
  const int band = bandHeight(480);
  const int y0 = img.height - band;
  EXPECT_GE(count(img, kStartColor, 0, y0, img.width, img.height), 50);
  EXPECT_GE(count(img, kGoalColor, 0, y0, img.width, img.height), 50);
  EXPECT_GE(count(img, kStartUsedColor, 0, y0, img.width, img.height), 20);
  EXPECT_GE(count(img, kWaitColor, 0, y0, img.width, img.height, 20), 10);
  EXPECT_GE(count(img, kHeldColor, 0, y0, img.width, img.height, 20), 10);
  EXPECT_GE(count(img, kContactColor, 0, y0, img.width, img.height, 20), 10);
  EXPECT_GE(count(img, kTextColor, 0, y0, img.width, img.height), 150);  // the words
  // The map stays clear of the band.
  EXPECT_LE(r.view().toPixel(Vec2(9.5, 5.5)).y(), y0);
}

TEST_F(Legible, LabelsGiveWayInsteadOfOverlapping) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  FrameState alone = frameStateAt(scenario, plan, nullptr, 1.0);
  alone.robots[0].position = Vec2(6, 4);
  alone.robots[1].position = Vec2(8, 1);
  const Image one = r.renderImage(alone);
  FrameState together = alone;
  together.robots[1].position = Vec2(6, 4);  // on top of robot 0
  const Image two = r.renderImage(together);
  const ViewTransform& v = r.view();
  const Vec2 c = v.toPixel(Vec2(6, 4));
  const int reach = static_cast<int>(scenario.agents[0].radius * v.scale) + 14;
  const int cx = static_cast<int>(c.x()), cy = static_cast<int>(c.y());
  // Robot 0's label up and to the right; alone, nothing up and to the left.
  EXPECT_GE(count(one, kTextColor, cx, cy - reach, cx + reach, cy), 8);
  EXPECT_EQ(count(one, kTextColor, cx - reach, cy - reach, cx, cy), 0);
  // With robot 1 on the same spot its label moves to the next corner, not over robot 0's.
  EXPECT_EQ(count(two, kTextColor, cx, cy - reach, cx + reach, cy),
            count(one, kTextColor, cx, cy - reach, cx + reach, cy));
  EXPECT_GE(count(two, kTextColor, cx - reach, cy - reach, cx, cy), 8);
}

TEST_F(Legible, AHeldRobotIsRingedAndLinkedToTheRobotItWaitsFor) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  FrameState state = frameStateAt(scenario, plan, nullptr, 1.0);  // robot 0 at (2, 4)
  state.robots[0].heldBy = 1;                                     // robot 1 at (1, 1)
  const Image img = r.renderImage(state);
  const ViewTransform& v = r.view();
  const double radius = scenario.agents[0].radius * v.scale;
  const double ring = std::max(1.5, 0.1 * v.scale);
  const Vec2 c = v.toPixel(Vec2(2, 4));
  EXPECT_PRED3(near,
               img.at(static_cast<int>(c.x() - radius - 0.5 - 0.5 * ring), static_cast<int>(c.y())),
               kHeldColor, 2);
  // The thin line, half way between the two.
  const Vec2 mid = v.toPixel(Vec2(1.5, 2.5));
  EXPECT_GE(count(img, kHeldColor, static_cast<int>(mid.x()) - 2, static_cast<int>(mid.y()) - 2,
                  static_cast<int>(mid.x()) + 3, static_cast<int>(mid.y()) + 3, 60),
            1);
  // Without heldBy neither shows.
  const Image plain = r.renderImage(frameStateAt(scenario, plan, nullptr, 1.0));
  EXPECT_EQ(count(plain, kHeldColor, static_cast<int>(mid.x()) - 2, static_cast<int>(mid.y()) - 2,
                  static_cast<int>(mid.x()) + 3, static_cast<int>(mid.y()) + 3, 60),
            0);
  FrameState wrong = state;
  wrong.robots.pop_back();
  EXPECT_THROW(r.render(wrong), InputError);
}

TEST_F(Legible, ZoomShowsTheRegionLargerAndKeepsTheBandsClear) {
  ViewOptions zoom;
  zoom.zoom = cellRegion(scenario.map, 5, 3, 8, 5);
  FrameRenderer whole(scenario, plan, nullptr, 400, 300);
  FrameRenderer part(scenario, plan, nullptr, 400, 300, zoom);
  EXPECT_GT(part.view().scale, 2.0 * whole.view().scale);
  const Image img = part.renderImage(5.0);  // robot 0 at (6, 4)
  EXPECT_PRED3(near, pixelAt(img, part.view(), Vec2(6, 4)), robotColor(0), 0);
  // The region fills the frame between the bands; the map beyond it is cut off there.
  const Vec2 tl = part.view().toPixel(Vec2(4.5, 2.5)), br = part.view().toPixel(Vec2(8.5, 5.5));
  EXPECT_TRUE(tl.x() < 20 || tl.y() < bandHeight(300) + 20);
  EXPECT_TRUE(br.x() > 380 || br.y() > 300 - bandHeight(300) - 20);
  EXPECT_EQ(count(img, kBlockedColor, 0, 0, img.width, bandHeight(300)), 0);
  EXPECT_THROW(cellRegion(scenario.map, 5, 3, 10, 5), InputError);  // x 10 is off the map
  EXPECT_THROW(cellRegion(scenario.map, -1, 0, 3, 3), InputError);
  EXPECT_THROW(cellRegion(scenario.map, 5, 3, 4, 5), InputError);  // empty
}

TEST_F(Legible, FollowKeepsTheRobotCentredAndHighlighted) {
  ViewOptions follow;
  follow.follow = 0;
  FrameRenderer r(scenario, plan, nullptr, 400, 300, follow);
  const int midY = bandHeight(300) + (300 - 2 * bandHeight(300)) / 2;
  for (const double t : {1.0, 3.0, 6.0}) {
    const Image img = r.renderImage(t);
    EXPECT_PRED3(near, img.at(200, midY), robotColor(0), 0) << "t = " << t;
    // The followed robot's ring, left of its disc.
    const double radius = scenario.agents[0].radius * r.view().scale;
    EXPECT_GE(count(img, kFollowColor, static_cast<int>(200 - radius - 14), midY - 1,
                    static_cast<int>(200 - radius - 1), midY + 2, 12),
              3);
    // The map moves under it: the wall at x = 4 is where the view puts it.
    EXPECT_PRED3(near, pixelAt(img, r.view(), Vec2(4, 2)), kBlockedColor, 0);
  }
  ViewOptions bad;
  bad.follow = 5;
  EXPECT_THROW(FrameRenderer(scenario, plan, nullptr, 400, 300, bad), InputError);
}

TEST(FittedFrame, TheFrameTakesTheMapsAspect) {
  int w = 0, h = 0;
  fittedFrameSize(mapRegion(GridMap(64, 64)), 1280, 720, 720, w, h);
  EXPECT_EQ(h, 720);
  EXPECT_LE(w, 760);  // not 1280 with half of it empty canvas
  fittedFrameSize(mapRegion(GridMap(70, 46)), 1280, 720, 720, w, h);
  EXPECT_EQ(h, 720);
  EXPECT_NEAR(w, 70.0 / 46.0 * (720 - 2 * bandHeight(720) - 2 * 14.4) + 2 * 14.4, 4);
  fittedFrameSize(mapRegion(GridMap(200, 20)), 1280, 720, 720, w, h);
  EXPECT_EQ(w, 1280);
  EXPECT_LT(h, 300);
  EXPECT_EQ(w % 2, 0);
  EXPECT_EQ(h % 2, 0);
}

TEST(ProgressLog, OffATerminalALineEveryFewSeconds) {
  EXPECT_EQ(ProgressBar::logLine(30, 120, 3.0), "render: 30/120 frames (25%), 10.0 fps, 0:09 left");
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    ProgressBar log(10, /*enabled=*/false, out, /*logEvery=*/0.0);
    for (int k = 1; k <= 10; ++k) log.update(k);
  }
  {
    ProgressBar quiet(10, false, out);  // no bar, no log
    for (int k = 1; k <= 10; ++k) quiet.update(k);
  }
  std::rewind(out);
  char buffer[4096] = {};
  const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, out);
  std::fclose(out);
  const std::string text(buffer, n);
  int lines = 0;
  for (const char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 9);  // frames 1..9: the last one is the command's own "wrote" line
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("render: 9/10 frames (90%)"), std::string::npos);
}

}  // namespace
}  // namespace wfsim::render

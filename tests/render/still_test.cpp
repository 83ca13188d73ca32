// Pixel tests on rendered stills of a small hand-made execution.

#include <gtest/gtest.h>

#include "pixel_util.hpp"
#include "render_fixtures.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/frame_renderer.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::render {
namespace {

class Still : public ::testing::Test {
 protected:
  Scenario scenario = testing::smallScenario();
  Plan plan = testing::smallPlan();
};

TEST_F(Still, CellsHaveTheirColours) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  const Image img = r.renderImage(1.0);
  const ViewTransform& v = r.view();
  EXPECT_GT(v.scale, 20.0);
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(4, 2)), kBlockedColor, 0);
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(6, 1)), kFreeColor, 0);
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(8, 4.35)), kGoalColor,
               0);                                                 // robot 0's goal, off its path
  EXPECT_PRED3(near, img.at(1, img.height - 2), kCanvasColor, 0);  // the margin
  // Rows are not flipped: the wall spans rows 1..3, row 4 below it is free.
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(4, 1)), kBlockedColor, 0);
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(4, 4.35)), kFreeColor, 0);
  // Robot 1 waits on its start until t = 2: dark blue around it; once it has left, toned down.
  EXPECT_PRED3(near, pixelAt(img, v, Vec2(1.45, 1.45)), kStartColor, 0);
  const Image later = r.renderImage(5.0);
  EXPECT_PRED3(near, pixelAt(later, v, Vec2(1, 1.35)), kStartUsedColor, 0);
  EXPECT_PRED3(near, pixelAt(later, v, Vec2(3.45, 1.45)), kGoalUsedColor, 0);  // robot 1 is home
  EXPECT_PRED3(near, pixelAt(later, v, Vec2(8.45, 4.45)), kGoalColor, 0);      // robot 0 is not
}

TEST_F(Still, TheViewFitsTheMapWithAMargin) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  const ViewTransform& v = r.view();
  const Vec2 topLeft = v.toPixel(Vec2(-0.5, -0.5));
  const Vec2 bottomRight = v.toPixel(Vec2(9.5, 5.5));
  EXPECT_GE(topLeft.x(), 5.0);
  EXPECT_GE(topLeft.y(), 20.0);  // below the status line
  EXPECT_LE(bottomRight.x(), 395.0);
  EXPECT_LE(bottomRight.y(), 295.0);
  // Fitted: the map fills the width or the height up to the margins.
  EXPECT_TRUE(bottomRight.x() - topLeft.x() > 370.0 || bottomRight.y() - topLeft.y() > 250.0);
}

TEST_F(Still, RobotsAreDiscsOfTheirColourAndTrueRadius) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  const Image img = r.renderImage(1.0);
  const ViewTransform& v = r.view();
  const Vec2 centre(2, 4);  // robot 0 at t = 1
  EXPECT_PRED3(near, pixelAt(img, v, centre), robotColor(0), 0);
  EXPECT_FALSE(near(robotColor(0), robotColor(1), 20));
  const double radius = scenario.agents[0].radius;
  // Inside the rim, the robot's colour; a pixel beyond the radius, not.
  EXPECT_PRED3(near, pixelAt(img, v, centre + Vec2(0, 0.75 * radius)), robotColor(0), 0);
  EXPECT_FALSE(near(pixelAt(img, v, centre + Vec2(0, radius + 3.0 / v.scale)), robotColor(0), 30));
  // Anti-aliased: along the rim some pixel is a blend, neither rim colour nor background.
  bool blended = false;
  const Vec2 c = v.toPixel(centre);
  for (int dy = 0; dy <= static_cast<int>(radius * v.scale) + 2; ++dy) {
    const Rgba p = img.at(static_cast<int>(c.x()), static_cast<int>(c.y()) + dy);
    blended = blended || (!near(p, kOutlineColor, 8) && !near(p, kFreeColor, 8) &&
                          !near(p, robotColor(0), 8) && !near(p, kGridColor, 8));
  }
  EXPECT_TRUE(blended);
}

TEST_F(Still, WaitingRobotIsRingedAndLabelsAndStatusAreDrawn) {
  FrameRenderer r(scenario, plan, nullptr, 400, 300);
  const Image img = r.renderImage(1.0);
  const ViewTransform& v = r.view();
  const double radius = scenario.agents[1].radius * v.scale;
  // Robot 1 waits at (1, 1): an orange ring just outside its rim (to the left, clear of the
  // label).
  const double ringMid = radius + 0.5 + 0.5 * std::max(1.5, 0.1 * v.scale);
  const Vec2 c = v.toPixel(Vec2(1, 1));
  EXPECT_PRED3(near, img.at(static_cast<int>(c.x() - ringMid), static_cast<int>(c.y())), kWaitColor,
               2);
  // Robot 0 moves: no ring.
  const Vec2 c0 = v.toPixel(Vec2(2, 4));
  EXPECT_FALSE(
      near(img.at(static_cast<int>(c0.x() - ringMid), static_cast<int>(c0.y())), kWaitColor, 40));
  // Its label "0" sits up and to the right of the disc.
  int labelPixels = 0;
  for (int y = static_cast<int>(c0.y() - radius - 12); y < c0.y(); ++y) {
    for (int x = static_cast<int>(c0.x()); x < c0.x() + radius + 12; ++x) {
      labelPixels += near(img.at(x, y), kTextColor, 0);
    }
  }
  EXPECT_GE(labelPixels, 8);
  // The status line in the top band.
  int statusPixels = 0;
  for (int y = 0; y < 18; ++y) {
    for (int x = 0; x < img.width; ++x) statusPixels += near(img.at(x, y), kTextColor, 0);
  }
  EXPECT_GE(statusPixels, 100);
}

TEST_F(Still, AContactOutlinesTheRobotAndMarksThePointLargerThanARobot) {
  sim::SimResult contacts;
  sim::ContactRecord c;
  c.start = 2.0;
  c.end = 3.0;
  c.a = 0;
  c.b = -1;
  c.wallCell = {4, 3};
  c.position = Vec2(6.0, 2.0);  // a free cell, so the marker is easy to see
  contacts.contacts.push_back(c);
  FrameRenderer r(scenario, plan, &contacts, 400, 300);
  const ViewTransform& v = r.view();
  const double s = v.scale;
  const double radius = scenario.agents[0].radius * s;
  // The red outline: a band outside the disc, left of it (clear of the label).
  const double band = radius + 0.5 + 0.5 * (0.5 * std::max(1.5, 0.1 * s) + std::max(2.5, 0.16 * s));
  auto leftOf = [&](const Image& img, const Vec2& p, double d) {
    const Vec2 q = v.toPixel(p);
    return img.at(static_cast<int>(q.x() - d), static_cast<int>(q.y()));
  };
  const double size = std::max(14.0, 3.2 * radius), w = std::max(2.0, 0.1 * s);
  const Vec2 ring = v.toPixel(Vec2(6.0, 2.0)) + Vec2(size - 0.5 * w, 0);
  auto ringAt = [&](const Image& img) {
    return img.at(static_cast<int>(ring.x()), static_cast<int>(ring.y()));
  };
  const Image before = r.renderImage(1.5);
  EXPECT_PRED3(near, pixelAt(before, v, Vec2(2.5, 4)), robotColor(0), 0);
  EXPECT_PRED3(near, ringAt(before), kFreeColor, 0);
  const Image during = r.renderImage(2.5);
  // The robot keeps its colour (no red disc hides it) and is outlined in red.
  EXPECT_PRED3(near, pixelAt(during, v, Vec2(3.5, 4)), robotColor(0), 0);
  EXPECT_PRED3(near, leftOf(during, Vec2(3.5, 4), band), kContactColor, 8);
  // The marker: a red ring larger than the robot around the contact point.
  EXPECT_GT(size, 2.0 * radius);
  EXPECT_PRED3(near, ringAt(during), kContactColor, 40);
  // The pair's names over the marker, in red.
  int named = 0;
  const Vec2 m = v.toPixel(Vec2(6.0, 2.0));
  for (int y = static_cast<int>(m.y() - 1.7 * size - 20); y < m.y() - size; ++y) {
    for (int x = static_cast<int>(m.x() - 60); x < m.x() + 60; ++x) {
      if (x >= 0 && y >= 0 && x < during.width) named += near(during.at(x, y), kContactColor, 0);
    }
  }
  EXPECT_GE(named, 20);
  // After the contact the outline is gone while the marker fades.
  const Image after = r.renderImage(3.5);
  EXPECT_PRED3(near, pixelAt(after, v, Vec2(4.5, 4)), robotColor(0), 0);
  EXPECT_FALSE(near(leftOf(after, Vec2(4.5, 4), band), kContactColor, 60));
  EXPECT_FALSE(near(ringAt(after), kFreeColor, 3));
  EXPECT_FALSE(near(ringAt(after), kContactColor, 3));
  // Long after, the marker is gone, but the contact list in the status corner stays.
  const Image late = r.renderImage(6.9);
  EXPECT_PRED3(near, ringAt(late), kFreeColor, 0);
  int listed = 0;
  for (int y = 0; y < late.height / 3; ++y) {
    for (int x = late.width / 2; x < late.width; ++x)
      listed += near(late.at(x, y), kContactColor, 0);
  }
  EXPECT_GE(listed, 30);
  int listedBefore = 0;
  for (int y = 0; y < before.height / 3; ++y) {
    for (int x = before.width / 2; x < before.width; ++x) {
      listedBefore += near(before.at(x, y), kContactColor, 0);
    }
  }
  EXPECT_EQ(listedBefore, 0);
}

TEST_F(Still, BadInputIsRefused) {
  EXPECT_THROW(FrameRenderer(scenario, plan, nullptr, 8, 8), InputError);
  Plan shorter = plan;
  shorter.schedule.pop_back();
  EXPECT_THROW(FrameRenderer(scenario, shorter, nullptr, 200, 200), InputError);
  sim::SimResult bad;
  bad.contacts.push_back({0.0, 1.0, 0, 7, {}, Vec2::Zero(), 0.1});
  EXPECT_THROW(FrameRenderer(scenario, plan, &bad, 200, 200), InputError);
}

}  // namespace
}  // namespace wfsim::render

namespace wfsim::render {
namespace {

// A waiting pickup is drawn on its cell from its release until it is picked up, its delivery's
// outline in its robot's colour while the robot carries it, the load on the robot; parking
// endpoints replace starts and goals; the status corner counts the tasks delivered.
TEST(StillLifelong, TasksLoadsAndTheDeliveredCount) {
  const Scenario s = testing::lifelongScenario();
  const Plan p = testing::lifelongPlan();
  const std::vector<TaskRecord> log = testing::lifelongLog();
  FrameRenderer r(s, p, nullptr, 400, 300);
  r.setTaskLog(log);
  const ViewTransform& v = r.view();
  const Image before = r.renderImage(0.25), waiting = r.renderImage(1.0);
  const Image carrying = r.renderImage(5.0), done = r.renderImage(8.0);
  const Vec2 pickup(3, 4);
  EXPECT_FALSE(near(pixelAt(before, v, pickup), kLoadColor, 10)) << pixelAt(before, v, pickup);
  EXPECT_PRED3(near, pixelAt(waiting, v, pickup), kLoadColor, 0);
  EXPECT_PRED3(near, pixelAt(carrying, v, pickup), kFreeColor, 0);  // picked up at t = 2
  // The delivery's outline, off the robot's path, while it is carried only.
  const Vec2 outline(7.66, 4.34);  // a corner: clear of the robot at (8, 4) and its label
  EXPECT_PRED3(near, pixelAt(waiting, v, outline), kFreeColor, 0);
  EXPECT_PRED3(near, pixelAt(carrying, v, outline), robotColor(0), 0);
  EXPECT_FALSE(near(pixelAt(done, v, outline), robotColor(0), 10));
  // The robot (at (2, 4) at t = 1, (6, 4) at t = 5) carries a load between pickup and delivery.
  EXPECT_PRED3(near, pixelAt(waiting, v, Vec2(2, 4)), robotColor(0), 0);
  EXPECT_PRED3(near, pixelAt(carrying, v, Vec2(6, 4)), kLoadColor, 0);
  // task1 waits at (6, 1) from t = 4 on; the robot's parking endpoint once it has left.
  EXPECT_PRED3(near, pixelAt(carrying, v, Vec2(6, 1)), kLoadColor, 0);
  EXPECT_PRED3(near, pixelAt(carrying, v, Vec2(1.4, 4.4)), kParkingColor, 0);
  // The status corner: the same time with task0 delivered at 7 or not yet (at 9) differs.
  const std::vector<TaskRecord> later = testing::lifelongLog(9.0);
  r.setTaskLog(later);
  const Image pending = r.renderImage(8.0);
  const int band = bandHeight(300);
  int differ = 0;
  for (int y = 0; y < band; ++y) {
    for (int x = 0; x < done.width; ++x) differ += !(done.at(x, y) == pending.at(x, y));
  }
  EXPECT_GT(differ, 5);
  EXPECT_PRED3(near, pixelAt(pending, v, outline), robotColor(0), 0);  // still carried
}

TEST(StillLarge, AMapBiggerThanTheFrameStillFitsWithSubPixelRobots) {
  Scenario s;
  s.map = GridMap(600, 400);
  s.agents.push_back({"a", {10, 10}, {590, 390}});
  s.agents.push_back({"b", {590, 10}, {10, 390}});
  const Plan p = testing::straightLinePlan(s);
  FrameRenderer r(s, p, nullptr, 320, 240);
  EXPECT_LT(r.view().scale, 1.0);
  const Image img = r.renderImage(100.0);
  EXPECT_PRED3(near, pixelAt(img, r.view(), Vec2(300, 390)), kFreeColor, 0);
  // Robot a, under a pixel across, and its path ahead still show where it is at t = 100.
  EXPECT_FALSE(
      near(pixelAt(img, r.view(), p.schedule[0].trajectory.positionAt(100.0)), kFreeColor, 10));
}

}  // namespace
}  // namespace wfsim::render

#include "wfsim/render/frame_state.hpp"

#include <gtest/gtest.h>

#include "render_fixtures.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/task_state.hpp"

namespace wfsim::render {
namespace {

TEST(FrameState, PositionsWaitingAndFinished) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  const FrameState at1 = frameStateAt(s, p, nullptr, 1.0);
  EXPECT_TRUE(at1.robots[0].position.isApprox(Vec2(2, 4)));
  EXPECT_FALSE(at1.robots[0].waiting);
  EXPECT_TRUE(at1.robots[1].waiting);  // resting at its start until t = 2
  EXPECT_EQ(at1.finished, 0);
  const FrameState at5 = frameStateAt(s, p, nullptr, 5.0);
  EXPECT_TRUE(at5.robots[1].finished);
  EXPECT_FALSE(at5.robots[1].waiting);
  EXPECT_FALSE(at5.robots[0].finished);
  EXPECT_EQ(at5.finished, 1);
  EXPECT_EQ(frameStateAt(s, p, nullptr, 7.0).finished, 2);
  EXPECT_FALSE(at5.haveContacts);
  EXPECT_DOUBLE_EQ(planEndTime(p), 7.0);
}

// A pickup waits from its release until it is picked up, then its delivery is pending and its
// robot carries it until it is delivered.
TEST(FrameState, TasksWaitArePendingAndDelivered) {
  const Scenario s = testing::lifelongScenario();
  const Plan p = testing::lifelongPlan();
  const std::vector<TaskRecord> log = testing::lifelongLog();
  auto at = [&](double t) {
    FrameState state = frameStateAt(s, p, nullptr, t);
    addTaskState(state, s, log);
    return state;
  };
  const FrameState before = at(0.25);
  EXPECT_TRUE(before.haveTasks);
  EXPECT_TRUE(before.tasks.empty());
  EXPECT_EQ(before.taskCount, 2);
  const FrameState waiting = at(1.0);
  ASSERT_EQ(waiting.tasks.size(), 1u);
  EXPECT_TRUE(waiting.tasks[0].pickup);
  EXPECT_EQ(waiting.tasks[0].cell, (Cell{3, 4}));
  EXPECT_FALSE(waiting.robots[0].carrying);
  const FrameState carrying = at(5.0);  // task1 released at 4, never picked up
  ASSERT_EQ(carrying.tasks.size(), 2u);
  EXPECT_FALSE(carrying.tasks[0].pickup);
  EXPECT_EQ(carrying.tasks[0].cell, (Cell{8, 4}));
  EXPECT_EQ(carrying.tasks[0].robot, 0);
  EXPECT_TRUE(carrying.tasks[1].pickup);
  EXPECT_EQ(carrying.tasks[1].cell, (Cell{6, 1}));
  EXPECT_TRUE(carrying.robots[0].carrying);
  EXPECT_EQ(carrying.delivered, 0);
  const FrameState done = at(7.0);
  EXPECT_EQ(done.delivered, 1);
  EXPECT_FALSE(done.robots[0].carrying);
  EXPECT_EQ(done.tasks.size(), 1u);
  FrameState state = frameStateAt(s, p, nullptr, 1.0);
  EXPECT_THROW(addTaskState(state, s, std::vector<TaskRecord>(1)), InputError);
}

TEST(FrameState, WaitingIsARestBeforeArrival) {
  Trajectory t;
  t.points = {{1, Vec2(0, 0)}, {2, Vec2(1, 0)}, {3, Vec2(1, 0)}, {4, Vec2(2, 0)}, {9, Vec2(2, 0)}};
  EXPECT_TRUE(waitingAt(t, 0.5));   // before its first waypoint
  EXPECT_FALSE(waitingAt(t, 1.5));  // moving
  EXPECT_TRUE(waitingAt(t, 2.0));
  EXPECT_TRUE(waitingAt(t, 2.9));
  EXPECT_FALSE(waitingAt(t, 3.5));
  EXPECT_FALSE(waitingAt(t, 5.0));  // arrived: finished, not waiting
}

TEST(FrameState, ContactTurnsBothRobotsRedAndLeavesAFadingMarker) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  sim::SimResult r;
  sim::ContactRecord c;
  c.start = 2.0;
  c.end = 3.0;
  c.a = 0;
  c.b = 1;
  c.position = Vec2(2.5, 2.5);
  r.contacts.push_back(c);
  sim::ContactRecord wall;
  wall.start = wall.end = 6.0;
  wall.a = 0;
  wall.b = -1;
  r.contacts.push_back(wall);

  const FrameState before = frameStateAt(s, p, &r, 1.9);
  EXPECT_FALSE(before.robots[0].inContact);
  EXPECT_TRUE(before.markers.empty());
  EXPECT_EQ(before.contactsSoFar, 0);
  EXPECT_TRUE(before.haveContacts);

  const FrameState during = frameStateAt(s, p, &r, 2.5);
  EXPECT_TRUE(during.robots[0].inContact);
  EXPECT_TRUE(during.robots[1].inContact);
  ASSERT_EQ(during.markers.size(), 1u);
  EXPECT_DOUBLE_EQ(during.markers[0].strength, 1.0);
  EXPECT_TRUE(during.markers[0].position.isApprox(Vec2(2.5, 2.5)));
  EXPECT_EQ(during.markers[0].a, 0);  // the pair, for its names over the marker
  EXPECT_EQ(during.markers[0].b, 1);
  EXPECT_EQ(during.contactsSoFar, 1);

  const FrameState after = frameStateAt(s, p, &r, 3.0 + 0.5 * kContactHold);
  EXPECT_FALSE(after.robots[0].inContact);
  ASSERT_EQ(after.markers.size(), 1u);  // the marker stays a moment, fading
  EXPECT_NEAR(after.markers[0].strength, 0.5, 1e-9);
  // Gone after kContactHold; only the wall contact's marker (begun at 6.0) may remain.
  for (const ContactMarker& m : frameStateAt(s, p, &r, 3.1 + kContactHold).markers) {
    EXPECT_EQ(m.b, -1);
  }
  EXPECT_TRUE(frameStateAt(s, p, &r, 6.3 + kContactHold).markers.empty());

  // A one-sample wall contact still shows for kMinContactShow.
  const FrameState wallHit = frameStateAt(s, p, &r, 6.0 + 0.5 * kMinContactShow);
  EXPECT_TRUE(wallHit.robots[0].inContact);
  EXPECT_FALSE(wallHit.robots[1].inContact);
  EXPECT_EQ(wallHit.contactsSoFar, 2);
}

}  // namespace
}  // namespace wfsim::render

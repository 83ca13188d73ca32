#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::sim {
namespace {

using testing::approachPlan;
using testing::openScenario;
using testing::planOf;

constexpr double r = kDefaultRadius;

SimResult run(const Scenario& s, const Plan& p, Mode mode = Mode::kDetect, double hz = 240.0) {
  SimOptions o;
  o.mode = mode;
  o.hz = hz;
  return simulate(s, p, o);
}

TEST(Contacts, HeadOnRobotsCollideAtThePredictedTimeAndDepth) {
  const Scenario s = openScenario(5, 1, {{{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}});
  const Plan p =
      planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(4, 0)}, {4, Vec2(0, 0)}}});
  const SimResult res = run(s, p);
  ASSERT_EQ(res.robotContacts, 1);
  EXPECT_EQ(res.wallContacts, 0);
  const ContactRecord& c = res.contacts.at(0);
  EXPECT_EQ(c.a, 0);
  EXPECT_EQ(c.b, 1);
  // Closing at speed 2, the gap of 4 - 2r shrinks past the tolerance at this time.
  const SimOptions o;
  const double predictedStart = (4.0 - (2 * r - o.tolerance)) / 2.0;
  const double predictedEnd = (4.0 + (2 * r - o.tolerance)) / 2.0;
  const double step = 1.0 / o.hz;
  EXPECT_GE(c.start, predictedStart);
  EXPECT_LE(c.start, predictedStart + step);
  EXPECT_LE(c.end, predictedEnd);
  EXPECT_GE(c.end, predictedEnd - step);
  // The centres pass through each other at t = 2, a sample time: full depth 2r.
  EXPECT_NEAR(c.maxDepth, 2 * r, 1e-5);
  EXPECT_NEAR(c.position.x(), 2.0, 1e-5);
  EXPECT_NEAR(c.position.y(), 0.0, 1e-5);
  // The validator predicts the same contact.
  const ValidationReport v = validatePlan(s, p);
  ASSERT_EQ(v.conflicts.size(), 1u);
  EXPECT_NEAR(c.start, v.conflicts[0].t, step + 1e-4);
  EXPECT_LT(res.maxTrackingError, 1e-5);
  EXPECT_EQ(res.disagreements, 0);
  EXPECT_EQ(res.steps, 960);
  EXPECT_DOUBLE_EQ(res.simulatedTime, 4.0);
  EXPECT_GT(res.realTimeFactor, 0.0);
}

TEST(Contacts, PhysicalModeRobotsPushAndFallBehind) {
  const Scenario s = openScenario(5, 1, {{{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}});
  const Plan p =
      planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(4, 0)}, {4, Vec2(0, 0)}}});
  const SimResult res = run(s, p, Mode::kPhysical);
  // They block each other head-on, so neither reaches the far end.
  EXPECT_EQ(res.robotContacts, 1);
  EXPECT_GT(res.maxTrackingError, 1.0);
  ASSERT_FALSE(res.contacts.empty());
  // Box2D leaves a penetration of the order of its linear slop, far less than the 2r of detect.
  EXPECT_LT(res.contacts[0].maxDepth, 0.05);
}

TEST(Contacts, PhysicalModeUnobstructedRobotsTrackExactly) {
  const Scenario s = openScenario(5, 5, {{{0, 0}, {4, 0}}, {{0, 4}, {4, 4}}});
  const Plan p = planOf(
      s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(0, 4)}, {2, Vec2(0, 4)}, {6, Vec2(4, 4)}}});
  const SimResult res = run(s, p, Mode::kPhysical);
  EXPECT_EQ(res.robotContacts + res.wallContacts, 0);
  EXPECT_LT(res.maxTrackingError, 1e-5);
}

TEST(Contacts, TouchingAndPartingIsNoContact) {
  const Scenario s = openScenario(4, 1, {{{0, 0}, {0, 0}}, {{3, 0}, {3, 0}}});
  const SimResult touch = run(s, approachPlan(s, 0.0));
  EXPECT_EQ(touch.robotContacts, 0);
  EXPECT_EQ(touch.disagreements, 0);
  EXPECT_TRUE(validatePlan(s, approachPlan(s, 0.0)).conflicts.empty());
  // Just inside the tolerance: still touching; just beyond it: one contact, once.
  EXPECT_EQ(run(s, approachPlan(s, 0.5e-4)).robotContacts, 0);
  const SimResult deeper = run(s, approachPlan(s, 3e-4));
  ASSERT_EQ(deeper.robotContacts, 1);
  EXPECT_NEAR(deeper.contacts[0].maxDepth, 3e-4, 1e-5);
}

// A robot at rest is parked to save work; in physical mode a robot driving into it must still
// push it away.
TEST(Contacts, PhysicalModePushesARobotAtRest) {
  const Scenario s = openScenario(6, 1, {{{3, 0}, {3, 0}}, {{0, 0}, {2, 0}}});
  // Agent 1 drives to x = 2.5, half a cell into agent 0, and stays there.
  const Plan p = planOf(s, {{{0, Vec2(3, 0)}}, {{0, Vec2(0, 0)}, {2.5, Vec2(2.5, 0)}}});
  const SimResult physical = run(s, p, Mode::kPhysical);
  ASSERT_EQ(physical.robotContacts, 1);
  // Agent 0 gives way by about 2r - 0.5, less Box2D's slop.
  EXPECT_GT(physical.maxTrackingError, 2 * r - 0.5 - 0.02);
  const SimResult detect = run(s, p);
  ASSERT_EQ(detect.robotContacts, 1);
  EXPECT_NEAR(detect.contacts[0].maxDepth, 2 * r - 0.5, 1e-5);
  EXPECT_LT(detect.maxTrackingError, 1e-5);
}

// A robot moving diagonally past the lower-left corner (2.5, 2.5) of the blocked cell (3, 3),
// reaching `graze` into it at the corner only.
Plan cornerGrazePlan(const Scenario& s, double graze) {
  const double c = 5.0 - std::sqrt(2.0) * (r - graze);  // the path is the line x + y = c
  const Vec2 mid(c / 2, c / 2);
  const Vec2 from = mid + Vec2(-1.5, 1.5), to = mid + Vec2(1.5, -1.5);
  // Arrive at the closest point on a sample time.
  return planOf(s, {{{0, from}, {3, mid}, {6, to}}});
}

TEST(Contacts, WallCornerGrazeCountsOnlyBeyondTheTolerance) {
  Scenario s = openScenario(7, 7, {{{1, 4}, {4, 1}}});
  s.map.setBlocked({3, 3}, true);
  const SimResult shallow = run(s, cornerGrazePlan(s, 0.5e-4));
  EXPECT_EQ(shallow.wallContacts, 0);
  EXPECT_EQ(shallow.disagreements, 0);
  const SimResult deep = run(s, cornerGrazePlan(s, 3e-4));
  ASSERT_EQ(deep.wallContacts, 1);
  EXPECT_EQ(deep.robotContacts, 0);
  const ContactRecord& c = deep.contacts.at(0);
  EXPECT_EQ(c.b, -1);
  EXPECT_EQ(c.wallCell, (Cell{3, 3}));
  EXPECT_NEAR(c.maxDepth, 3e-4, 1e-5);
  EXPECT_NEAR(c.position.x(), 2.5, 1e-3);
  EXPECT_NEAR(c.position.y(), 2.5, 1e-3);
  EXPECT_EQ(deep.disagreements, 0);
  // A clear pass touches nothing, and a straight run along a face is one contact, not one per
  // cell.
  EXPECT_EQ(run(s, cornerGrazePlan(s, -1e-3)).wallContacts, 0);
}

TEST(Contacts, SlidingAlongAWallIsOneContact) {
  Scenario s = openScenario(6, 3, {{{0, 1}, {5, 1}}});
  for (int x = 0; x < 6; ++x) s.map.setBlocked({x, 2}, true);
  // Centre 0.01 too close to the wall face y = 1.5 over the whole run.
  const double y = 1.5 - r + 0.01;
  const SimResult res = run(s, planOf(s, {{{0, Vec2(0, y)}, {5, Vec2(5, y)}}}));
  ASSERT_EQ(res.wallContacts, 1);
  EXPECT_NEAR(res.contacts[0].maxDepth, 0.01, 1e-5);
  EXPECT_DOUBLE_EQ(res.contacts[0].start, 0.0);
  EXPECT_DOUBLE_EQ(res.contacts[0].end, 5.0);
}

TEST(Contacts, MapBorderIsAWall) {
  const Scenario s = openScenario(3, 3, {{{0, 0}, {2, 0}}});
  const SimResult res =
      run(s, planOf(s, {{{0, Vec2(0, 0)}, {1, Vec2(0, -0.3)}, {2, Vec2(0, 0)}, {4, Vec2(2, 0)}}}));
  ASSERT_EQ(res.wallContacts, 1);
  EXPECT_EQ(res.contacts[0].wallCell, (Cell{0, -1}));
  EXPECT_NEAR(res.contacts[0].maxDepth, r + 0.3 - 0.5, 1e-5);
}

TEST(Contacts, SweptTestCatchesAGrazeBetweenSamples) {
  Scenario s = openScenario(7, 7, {{{1, 4}, {4, 1}}});
  s.map.setBlocked({3, 3}, true);
  // One sample per second and the closest point, 0.01 deep, half-way between two samples,
  // where both samples are clear of the corner.
  const double c = 5.0 - std::sqrt(2.0) * (r - 0.01);
  const Vec2 mid(c / 2, c / 2), dir = Vec2(1, -1).normalized();
  const Plan p = planOf(s, {{{0, mid - 2.5 * dir}, {5, mid + 2.5 * dir}}});
  const SimResult res = run(s, p, Mode::kDetect, 1.0);
  EXPECT_EQ(res.wallContacts, 0);
  ASSERT_EQ(res.disagreements, 1);
  const Disagreement& d = res.disagreementList.at(0);
  EXPECT_TRUE(d.sweptSaw);
  EXPECT_EQ(d.a, 0);
  EXPECT_EQ(d.b, -1);
  EXPECT_EQ(d.wallCell, (Cell{3, 3}));
  EXPECT_NEAR(d.sweptDepth, 0.01, 1e-5);
  EXPECT_NEAR(d.t, 2.0, 1e-9);
  // At 240 Hz the samples see it.
  EXPECT_EQ(run(s, p).wallContacts, 1);
}

TEST(Contacts, MalformedSchedulesAndOptionsAreInputErrors) {
  const Scenario s = openScenario(5, 1, {{{0, 0}, {4, 0}}});
  const Plan ok = planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}});
  auto withOptions = [&](auto edit) {
    SimOptions o;
    edit(o);
    return o;
  };
  EXPECT_THROW(simulate(s, ok, withOptions([](SimOptions& o) { o.hz = 0; })), InputError);
  EXPECT_THROW(simulate(s, ok, withOptions([](SimOptions& o) { o.hz = NAN; })), InputError);
  EXPECT_THROW(simulate(s, ok, withOptions([](SimOptions& o) { o.tolerance = -1; })), InputError);
  EXPECT_THROW(simulate(s, ok, withOptions([](SimOptions& o) {
                          o.delays = {{3, 0, 1}};
                        })),
               InputError);
  EXPECT_THROW(simulate(s, planOf(s, {{{0, Vec2(0, 0)}, {-1, Vec2(4, 0)}}}), SimOptions{}),
               InputError);
  EXPECT_THROW(simulate(s, planOf(s, {{}}), SimOptions{}), InputError);
  EXPECT_THROW(simulate(s, planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4e9, 0)}}}), SimOptions{}),
               InputError);
  EXPECT_THROW(simulate(s, Plan{}, SimOptions{}), InputError);
  // A plan that would take too many steps is refused up front instead of running for hours.
  EXPECT_THROW(
      simulate(s, planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}, {9e5, Vec2(4, 0)}}}), SimOptions{}),
      InputError);
  // Speeds no robot can have are executed, not rejected: Box2D clamps, tracking error shows it.
  const SimResult jump =
      simulate(s, planOf(s, {{{0, Vec2(0, 0)}, {1, Vec2(0, 0)}, {1, Vec2(4, 0)}}}), SimOptions{});
  EXPECT_GT(jump.maxTrackingError, 1.0);
}

}  // namespace
}  // namespace wfsim::sim

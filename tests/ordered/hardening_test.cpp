// Issue 33's reproductions: deadlocks on plans passing in the sliver between kOrderTolerance and
// kContactTolerance, contacts of physical bodies braking at a hold, and runs that do not finish.

#include <gtest/gtest.h>

#include <cmath>

#include "../oracle.hpp"
#include "ordered_test_util.hpp"
#include "wfsim/dependency_graph.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::sim {
namespace {

using testing::ordered;

// Two robots of radius 0.5 on a 12x3 map pass head-on 0.9e-6 deeper than touching, which the
// model allows: a drives along row 1, b along row 2 with its middle stretch 0.9e-6 lower.
Scenario headOn() {
  Scenario s = testing::openScenario(12, 3, {{{0, 1}, {11, 1}}, {{11, 2}, {0, 2}}});
  for (Agent& a : s.agents) a.radius = 0.5;
  return s;
}

Plan headOnPlan(const Scenario& s) {
  const double y = 2.0 - 0.9e-6;
  return testing::planOf(s, {{{0, Vec2(0, 1)}, {11, Vec2(11, 1)}},
                             {{0, Vec2(11, 2)},
                              {1.0000001, Vec2(10, y)},
                              {10.0000001, Vec2(1, y)},
                              {11.0000002, Vec2(0, 2)}}});
}

// Both robots arrive, the executed motion passes the validator and keeps to the plan's paths.
void expectFinished(const Scenario& s, const Plan& plan, const SimOptions& o,
                    const std::string& what) {
  const SimResult r = simulate(s, plan, o);
  EXPECT_TRUE(r.allReached) << what;
  EXPECT_EQ(r.unfinished, Unfinished::kNo) << what;
  EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << what;
  if (o.mode == Mode::kDetect) {
    const ValidationReport report = validatePlan(s, executedReference(plan, r));
    EXPECT_TRUE(report.valid()) << what << ": "
                                << (report.conflicts.empty() ? ""
                                                             : describe(report.conflicts[0], s));
  }
}

// Issue 33, 1: the two stretch pairs gave dependencies both ways, a deadlock once either robot
// was late ("0 of 2 robots reached", exit 0).
TEST(OrderedHardening, HeadOnPassDeeperThanTouchingDoesNotDeadlock) {
  const Scenario s = headOn();
  const Plan plan = headOnPlan(s);
  ASSERT_TRUE(validatePlan(s, plan).valid());
  // No timing of the two can overlap them by more than the model allows: nothing to order.
  EXPECT_EQ(DependencyGraph(s, plan).dependencies().size(), 0u);
  expectFinished(s, plan, ordered(), "undisturbed");
  SimOptions delayed = ordered();
  delayed.delays = {{0, 0.0, 5.0}};
  expectFinished(s, plan, delayed, "--delay a:0:5");
  for (const std::uint64_t seed : {3, 4, 5, 7}) {
    SimOptions o = ordered();
    o.stalls = Stalls{0.5, 1.0, 5.0, seed};
    expectFinished(s, plan, o, "--stalls 0.5:1:5:" + std::to_string(seed));
    o.mode = Mode::kPhysical;
    o.maxAccel = 2.0;
    expectFinished(s, plan, o, "physical --stalls 0.5:1:5:" + std::to_string(seed));
  }
}

// Issue 33, 1: a leader standing on its stretch's end vertex (here its goal) still counted as on
// the stretch, so a follower planned to pass the goal 0.9e-6 deeper than touching was held for
// ever. Both robots run slowed down, so that every dependency is checked at every step.
TEST(OrderedHardening, LeaderAtItsGoalReleasesItsFollowers) {
  Scenario s = testing::openScenario(12, 3, {{{0, 1}, {6, 1}}, {{11, 2}, {0, 2}}});
  for (Agent& a : s.agents) a.radius = 0.5;
  // b passes a's goal (6, 1) 0.9e-6 deeper than touching, after a has arrived, and a's path
  // 1.5e-6 deep near x = 1, long after a has left.
  const Plan plan = testing::planOf(s, {{{0, Vec2(0, 1)}, {6, Vec2(6, 1)}},
                                        {{0, Vec2(11, 2)},
                                         {1, Vec2(11, 2)},
                                         {6.0000001, Vec2(6, 2.0 - 0.9e-6)},
                                         {11.0000002, Vec2(1, 2.0 - 1.5e-6)},
                                         {12.0000003, Vec2(0, 2)}}});
  ASSERT_TRUE(validatePlan(s, plan).valid());
  const DependencyGraph g(s, plan);
  ASSERT_FALSE(g.dependencies().empty());
  for (const Dependency& d : g.dependencies()) {
    EXPECT_EQ(d.leader, 0);
  }
  SimOptions o = ordered();
  o.slowdown = Slowdown{1.0, 2.0, 1};
  expectFinished(s, plan, o, "--slowdown 1:2:1");
  EXPECT_EQ(g.criticalPoint(g.dependencies().front(), g.path(0).length()), kInfinity);
}

// Property (issue 33, 1): plans of radius-0.5 robots, their radii then grown so that every pass
// at touching distance lies in the sliver between kOrderTolerance and kContactTolerance (a robot
// following another one cell behind, two passing side by side), executed under random stalls,
// delays and slowdowns: every run finishes, and its motion passes the validator.
TEST(OrderedHardening, PlansInTheSliverNeverDeadlock) {
  Rng rng(5);
  int runs = 0;
  for (int inst = 0; inst < (testing::sanitized() ? 3 : 10); ++inst) {
    const GridMap map = testing::pillarMap(15, 13, 0.6, rng);
    Scenario s = generateWellFormed(map, "", 14, 1200 + inst, Layout::kRandom);
    for (Agent& a : s.agents) a.radius = 0.5;
    for (const std::string algo : {"c-repair", "aa-repair", "c-sipp", "aa-sipp"}) {
      const Evaluation run = testing::runAlgo(algo, s);
      ASSERT_EQ(run.status.kind, StatusKind::kSolved) << algo << " " << inst;
      // Grown by 0.38e-6..0.5e-6 each, or less where the plan passes deeper than touching.
      Scenario grown = s;
      for (const double by : {rng.uniform(0.38e-6, 0.5e-6), 0.2e-6, 0.0}) {
        for (Agent& a : grown.agents) a.radius = 0.5 + by;
        if (validatePlan(grown, run.plan).valid()) break;
      }
      ASSERT_TRUE(validatePlan(grown, run.plan).valid());
      for (int k = 0; k < 3; ++k) {
        SimOptions o = ordered();
        o.stalls = Stalls{rng.uniform(0.05, 0.5), 0.5, rng.uniform(0.5, 4.0), rng.next()};
        o.delays = {{static_cast<int>(rng.below(s.agents.size())), rng.uniform(0, 8), 3.0}};
        if (k == 1) o.slowdown = Slowdown{0.3, 1.5, rng.next()};
        expectFinished(grown, run.plan, o, algo + " instance " + std::to_string(inst));
        ++runs;
      }
    }
  }
  EXPECT_GT(runs, 0);
}

// Issue 33, 2: a follower closing up on a delayed leader in an aisle, then held. The body drives
// one velocity a step; at a high acceleration or a low step rate the reference used to brake
// later than the body could (overshooting it by about a dt^2), so the bodies touched.
TEST(OrderedHardening, HeldBodyBrakesInTimeAtEveryLimitAndRate) {
  const Scenario s = testing::aisle(14, {{{2, 1}, {13, 1}}, {{0, 1}, {11, 1}}}, 0.5);
  // The follower drives one cell behind its leader: touching.
  const Plan plan = testing::planOf(s, {{{0, Vec2(2, 1)}, {11, Vec2(13, 1)}},
                                        {{0, Vec2(0, 1)}, {1, Vec2(1, 1)}, {11, Vec2(11, 1)}}});
  ASSERT_TRUE(validatePlan(s, plan).valid());
  for (const double accel : {0.5, 5.0, 20.0, 1000.0}) {
    for (const double hz : {10.0, 30.0, 60.0, 240.0}) {
      SimOptions o = ordered(Mode::kPhysical);
      o.delays = {{0, 3.0, 2.0}};
      o.maxAccel = accel;
      o.hz = hz;
      const SimResult r = simulate(s, plan, o);
      const std::string what = "a = " + std::to_string(accel) + ", " + std::to_string(hz) + " Hz";
      EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << what;
      EXPECT_TRUE(r.allReached) << what;
      EXPECT_GT(r.agents[1].held, 0.0) << what;
      // The bodies stay on their references to float rounding.
      EXPECT_LT(r.maxTrackingError, 5e-5) << what;
    }
  }
}

// Property (issue 33, 2): random instances, every planner, random stalls and delays, random
// acceleration limits over four orders of magnitude and step rates from 15 to 480 Hz, sometimes
// a speed limit; Box2D counts no contact in physical mode, and every robot arrives.
TEST(OrderedHardening, PhysicalRunsTouchAtNoLimitAndNoRate) {
  Rng rng(33);
  testing::forEachRandomPlan(
      17, testing::sanitized() ? 2 : 10, 13, 11, 10, 3300, {"c-repair", "aa-sipp", "ecbs", "lacam"},
      [&](const Scenario& s, const Plan& plan, const std::string& what) {
        SimOptions o = ordered(Mode::kPhysical);
        o.maxAccel = std::pow(10.0, rng.uniform(-0.5, 3.0));
        if (rng.uniform() < 0.3) o.maxSpeed = rng.uniform(0.5, 3.0);
        const double rates[] = {15, 30, 60, 120, 240, 480};
        o.hz = rates[rng.below(6)];
        o.stalls = Stalls{rng.uniform(0.0, 0.4), 0.5, rng.uniform(0.5, 3.0), rng.next()};
        o.delays = {{static_cast<int>(rng.below(s.agents.size())), rng.uniform(0, 6), 2.0}};
        const SimResult r = simulate(s, plan, o);
        const std::string where = what + " a = " + std::to_string(o.maxAccel) +
                                  " v = " + std::to_string(o.maxSpeed) + " at " +
                                  std::to_string(o.hz) + " Hz";
        EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << where;
        EXPECT_TRUE(r.allReached) << where;
      });
}

// Issue 33, 5: the executed motion is written as pieces: a follower closing up on a delayed leader
// and driving behind it at the leader's speed is a few pieces at any step rate, not a waypoint a
// step; the pieces lie within kMergeTolerance of the motion, which the validator accepts.
TEST(OrderedHardening, ExecutedMotionIsPiecesAtAnyStepRate) {
  const Scenario s = testing::aisle(14, {{{1, 1}, {12, 1}}, {{0, 1}, {10, 1}}});
  // The follower drives 1.2 cells behind; its leader stops at t = 3 for 2 s.
  const Plan plan = testing::planOf(s, {{{0, Vec2(1, 1)}, {11, Vec2(12, 1)}},
                                        {{0, Vec2(0, 1)}, {0.2, Vec2(0, 1)}, {10.2, Vec2(10, 1)}}});
  ASSERT_TRUE(validatePlan(s, plan).valid());
  std::size_t fewest = 1000, most = 0;
  for (const double hz : {240.0, 2400.0, 24000.0}) {
    SimOptions o = ordered();
    o.hz = hz;
    o.delays = {{0, 3.0, 2.0}};
    o.slowdown = Slowdown{1.0, 1.25, 1};  // both slowed: the leader lags all the way
    const SimResult r = simulate(s, plan, o);
    ASSERT_TRUE(r.allReached);
    EXPECT_GT(r.agents[1].held, 1.0) << hz;
    const std::size_t n = r.executed[1].points.size();
    fewest = std::min(fewest, n);
    most = std::max(most, n);
    EXPECT_TRUE(validatePlan(s, executedReference(plan, r)).valid()) << hz;
  }
  EXPECT_LE(most, 10u);
  EXPECT_LE(most, fewest + 2);
}

}  // namespace
}  // namespace wfsim::sim

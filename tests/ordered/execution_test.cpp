#include <gtest/gtest.h>

#include "../oracle.hpp"
#include "ordered_test_util.hpp"
#include "wfsim/sim/faults.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::sim {
namespace {

using testing::ordered;

// Every executed trajectory keeps to its planned path: each executed waypoint lies on it.
void expectOnPlannedPath(const Plan& plan, const Plan& executed) {
  for (std::size_t i = 0; i < plan.schedule.size(); ++i) {
    const auto& pts = plan.schedule[i].trajectory.points;
    for (const Waypoint& w : executed.schedule[i].trajectory.points) {
      double best = kInfinity;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const Vec2 a = pts[k].p, e = pts[k + 1].p - a;
        const double l2 = e.squaredNorm();
        const double f = l2 > 0 ? std::clamp((w.p - a).dot(e) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, (w.p - (a + e * f)).norm());
      }
      if (pts.size() == 1) best = (w.p - pts[0].p).norm();
      ASSERT_LT(best, 1e-9) << plan.schedule[i].name << " leaves its path at t = " << w.t;
    }
  }
}

// The delays make timed execution collide; ordered execution of the same delays has no contact.
SimResult orderedWhereTimedCollides(const Scenario& s, const Plan& plan,
                                    const std::vector<Delay>& delays) {
  SimOptions timed;
  timed.delays = delays;
  EXPECT_GT(simulate(s, plan, timed).robotContacts, 0);
  SimOptions o = ordered();
  o.delays = delays;
  const SimResult r = simulate(s, plan, o);
  EXPECT_EQ(r.robotContacts + r.wallContacts, 0);
  return r;
}

TEST(OrderedExecution, StalledCrossingHoldsInsteadOfColliding) {
  const Scenario s = testing::twoCrossings();
  const Plan plan = testing::twoCrossingsPlan(s);
  ASSERT_TRUE(validatePlan(s, plan).valid());
  const SimResult r = orderedWhereTimedCollides(s, plan, {{1, 0.0, 2.0}});
  EXPECT_TRUE(r.allReached);
  EXPECT_GT(r.agents[0].held, 0.5);
  ASSERT_FALSE(r.holds.empty());
  EXPECT_EQ(r.holds.front().agent, 0);
  EXPECT_EQ(r.holds.front().waitsFor, 1);
  const Plan executed = executedReference(plan, r);
  const ValidationReport report = validatePlan(s, executed);
  EXPECT_TRUE(report.valid()) << (report.conflicts.empty() ? "" : describe(report.conflicts[0], s));
  expectOnPlannedPath(plan, executed);
  // Agent 1 is two seconds late; agent 0 waits for it at the first crossing only.
  EXPECT_NEAR(r.agents[1].arrival, 14.0, 1e-6);
  EXPECT_GT(r.agents[0].arrival, 10.5);
}

// An aisle one cell wide: the leader drives from x = 1, its follower one cell behind it.
Scenario aisle() {
  return testing::aisle(12, {{{1, 1}, {11, 1}}, {{0, 1}, {10, 1}}});
}
Plan aislePlan(const Scenario& s) {
  return testing::planOf(
      s, {{{0, Vec2(1, 1)}, {10, Vec2(11, 1)}}, {{0, Vec2(0, 1)}, {10, Vec2(10, 1)}}});
}

TEST(OrderedExecution, FollowerDrivesBehindItsLeader) {
  const Scenario s = aisle();
  const Plan plan = aislePlan(s);
  ASSERT_TRUE(validatePlan(s, plan).valid());
  {
    // The leader stops for 2 s in mid-aisle: the follower closes up and waits only as long.
    const SimResult r = orderedWhereTimedCollides(s, plan, {{0, 3.0, 2.0}});
    EXPECT_NEAR(r.agents[0].arrival, 12.0, 1e-6);
    EXPECT_EQ(r.agents[0].held, 0.0);
    // It gains the gap of 1 - 2r on the stop, then drives on at once behind the leader: waiting
    // for the leader to leave the aisle would cost it more than 4 s.
    const double gap = 1.0 - 2 * s.agents[0].radius;
    EXPECT_NEAR(r.agents[1].held, 2.0 - gap, 0.02);
    EXPECT_LT(r.agents[1].arrival, 12.0 + 0.02);
    EXPECT_TRUE(validatePlan(s, executedReference(plan, r)).valid());
  }
  {
    // The follower stalls, the leader does not: nobody is held.
    SimOptions o = ordered();
    o.delays = {{1, 3.0, 2.0}};
    const SimResult r = simulate(s, plan, o);
    EXPECT_EQ(r.heldTime, 0.0);
    EXPECT_NEAR(r.agents[0].arrival, 10.0, 1e-9);
    EXPECT_NEAR(r.agents[1].arrival, 12.0, 1e-6);
  }
}

// Undisturbed, ordered execution is the plan: every arrival to 1e-6, nobody held.
TEST(OrderedExecution, UndisturbedRunReproducesEveryPlannersTiming) {
  testing::forEachRandomPlan(21, testing::sanitized() ? 1 : 3, 15, 13, 12, 500,
                             {"c-repair", "aa-repair", "c-sipp", "aa-sipp", "ecbs", "naive"},
                             [](const Scenario& s, const Plan& plan, const std::string& what) {
                               const SimResult r = simulate(s, plan, ordered());
                               EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << what;
                               EXPECT_EQ(r.heldTime, 0.0) << what;
                               for (std::size_t i = 0; i < s.agents.size(); ++i)
                                 EXPECT_NEAR(r.agents[i].arrival, r.agents[i].plannedArrival, 1e-6)
                                     << what << " " << i;
                               // The executed motion is the plan's (robots on their plan push
                               // knots only where they leave a piece of it).
                               const Plan executed = executedReference(plan, r);
                               for (std::size_t i = 0; i < s.agents.size(); ++i) {
                                 const Trajectory& want = plan.schedule[i].trajectory;
                                 const Trajectory& got = executed.schedule[i].trajectory;
                                 for (double t = 0.0; t <= want.endTime() + 1.0; t += 0.37)
                                   ASSERT_LT((got.positionAt(t) - want.positionAt(t)).norm(), 1e-6)
                                       << what << " agent " << i << " t " << t;
                               }
                             });
}

// Property: random well-formed instances, every planner's plan, random stalls and delays. The
// executed motion never overlaps (dense sampling, independent of the closed forms), passes the
// validator, keeps to the planned paths, and every robot arrives.
TEST(OrderedExecution, RandomStallsNeverBringRobotsTogether) {
  Rng rng(8);
  int visited = 0;
  testing::forEachRandomPlan(
      8, testing::sanitized() ? 2 : 6, 15, 13, 14, 900,
      {"c-repair", "aa-repair", "c-sipp", "aa-sipp", "ecbs"},
      [&](const Scenario& s, const Plan& plan, const std::string& what) {
        SimOptions o = ordered();
        o.stalls = Stalls{rng.uniform(0.05, 0.5), 0.5, rng.uniform(0.5, 4.0), rng.next()};
        o.delays = {{static_cast<int>(rng.below(s.agents.size())), rng.uniform(0, 8), 3.0}};
        if (visited++ % 2 == 1) o.slowdown = Slowdown{0.3, 1.5, rng.next()};
        const SimResult r = simulate(s, plan, o);
        EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << what;
        EXPECT_TRUE(r.allReached) << what;
        const Plan executed = executedReference(plan, r);
        const ValidationReport report = validatePlan(s, executed);
        EXPECT_TRUE(report.conflicts.empty())
            << what << ": " << describe(report.conflicts.front(), s);
        EXPECT_TRUE(report.errors.empty()) << what << ": " << report.errors.front();
        const testing::SampledReport sampled = testing::sampledCheck(s, executed, 0.005);
        EXPECT_LE(sampled.worstDepth, kContactTolerance) << what << ": " << sampled.where;
        expectOnPlannedPath(plan, executed);
        for (std::size_t i = 0; i < s.agents.size(); ++i)
          EXPECT_GE(r.agents[i].arrival, r.agents[i].plannedArrival - 1e-9) << what;
      });
}

// Physical mode: Box2D bodies track the ordered reference under stalls without a contact; with
// an acceleration limit the bodies lag, and still neither touch nor deadlock.
TEST(OrderedExecution, PhysicalBodiesTrackTheOrderedReference) {
  std::uint64_t stallSeed = 4;
  testing::forEachRandomPlan(13, testing::sanitized() ? 1 : 3, 15, 13, 12, 700,
                             {"aa-repair", "c-sipp"},
                             [&](const Scenario& s, const Plan& plan, const std::string& what) {
                               ++stallSeed;
                               for (const double accel : {0.0, 0.5, 2.0}) {
                                 SimOptions o = ordered(Mode::kPhysical);
                                 o.stalls = Stalls{0.2, 1.0, 5.0, stallSeed};
                                 o.maxAccel = accel;
                                 const SimResult r = simulate(s, plan, o);
                                 const std::string where = what + " accel " + std::to_string(accel);
                                 EXPECT_EQ(r.robotContacts + r.wallContacts, 0) << where;
                                 EXPECT_TRUE(r.allReached) << where;
                                 if (accel == 0.0) {
                                   EXPECT_LT(r.maxTrackingError, 1e-4) << where;
                                 }
                               }
                             });
}

TEST(OrderedExecution, ResultFileKeepsHoldsAndMotion) {
  const Scenario s = testing::twoCrossings();
  const Plan plan = testing::twoCrossingsPlan(s);
  SimOptions o = ordered();
  o.delays = {{1, 0.0, 2.0}};
  o.stalls = Stalls{0.5, 1.0, 2.0, 9};
  const SimResult r = simulate(s, plan, o);
  testing::TempDir dir;
  writeSimResultFile(dir / "r.yaml", r, s);
  const SimResult back = readSimResultFile(dir / "r.yaml", s);
  EXPECT_EQ(back.execution, Execution::kOrdered);
  ASSERT_EQ(back.holds.size(), r.holds.size());
  for (std::size_t k = 0; k < r.holds.size(); ++k) {
    EXPECT_EQ(back.holds[k].agent, r.holds[k].agent);
    EXPECT_EQ(back.holds[k].waitsFor, r.holds[k].waitsFor);
    EXPECT_EQ(back.holds[k].start, r.holds[k].start);
    EXPECT_EQ(back.holds[k].end, r.holds[k].end);
  }
  ASSERT_EQ(back.executed.size(), r.executed.size());
  for (std::size_t i = 0; i < r.executed.size(); ++i) {
    ASSERT_EQ(back.executed[i].points.size(), r.executed[i].points.size());
    for (std::size_t k = 0; k < r.executed[i].points.size(); ++k) {
      EXPECT_EQ(back.executed[i].points[k].t, r.executed[i].points[k].t);
      EXPECT_EQ(back.executed[i].points[k].p, r.executed[i].points[k].p);
    }
    EXPECT_EQ(back.agents[i].arrival, r.agents[i].arrival);
    EXPECT_EQ(back.agents[i].held, r.agents[i].held);
  }
  EXPECT_EQ(back.stalls->seed, 9u);
  EXPECT_EQ(back.dependencies, r.dependencies);
  // What render draws is what was executed.
  const Plan drawn = executedReference(plan, back);
  EXPECT_EQ(drawn.schedule[0].trajectory.arrivalTime(), r.agents[0].arrival);
}

// Timed execution takes the same stalls from the same seed, as a rewritten schedule.
TEST(OrderedExecution, TimedStallsShiftTheSchedule) {
  const Scenario s = testing::twoCrossings();
  const Plan plan = testing::twoCrossingsPlan(s);
  const Stalls st{1.0, 2.0, 2.0, 1};
  const auto draws = drawStalls(plan, st);
  ASSERT_EQ(draws[1].size(), 3u);
  const Trajectory t = withStalls(plan.schedule[1].trajectory, draws[1]);
  EXPECT_DOUBLE_EQ(t.arrivalTime(), 12.0 + 6.0);
  SimOptions o = ordered();
  o.stalls = st;
  const SimResult r = simulate(s, plan, o);
  EXPECT_NEAR(r.agents[1].arrival, 18.0, 1e-6);
}

}  // namespace
}  // namespace wfsim::sim

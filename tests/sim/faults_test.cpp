#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/faults.hpp"

namespace wfsim::sim {
namespace {

const Trajectory kLine{{{0, Vec2(0, 0)}, {2, Vec2(2, 0)}, {4, Vec2(2, 2)}}};

TEST(Faults, StopHoldsThePositionThenResumesThePlanLater) {
  const Trajectory d = withStop(kLine, 1.5, 2.0);
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const double t = rng.uniform(0, 8);
    Vec2 expected;
    if (t < 1.5) {
      expected = kLine.positionAt(t);
    } else if (t < 3.5) {
      expected = kLine.positionAt(1.5);
    } else {
      expected = kLine.positionAt(t - 2.0);
    }
    EXPECT_NEAR((d.positionAt(t) - expected).norm(), 0.0, 1e-12) << "t = " << t;
  }
  EXPECT_DOUBLE_EQ(d.endTime(), 6.0);
  // A stop after the end or of no length changes nothing.
  EXPECT_EQ(withStop(kLine, 5.0, 3.0).points.size(), kLine.points.size());
  EXPECT_EQ(withStop(kLine, 1.0, 0.0).points.size(), kLine.points.size());
}

TEST(Faults, SlowdownStretchesTime) {
  const Trajectory s = slowedDown(kLine, 2.0);
  for (double t = 0; t < 10; t += 0.37)
    EXPECT_NEAR((s.positionAt(t) - kLine.positionAt(t / 2)).norm(), 0.0, 1e-12);
}

TEST(Faults, SlowdownPicksAgentsWithTheGivenProbability) {
  Plan plan;
  for (int i = 0; i < 1000; ++i) plan.schedule.push_back({"a" + std::to_string(i), kLine, {}});
  SimOptions o;
  o.slowdown = Slowdown{0.3, 1.5, 42};
  const Plan slowed = applyFaults(plan, o);
  int count = 0;
  for (const AgentPlan& a : slowed.schedule) count += a.trajectory.endTime() > 4.0;
  EXPECT_GT(count, 250);
  EXPECT_LT(count, 350);
  // The same seed picks the same robots.
  const Plan again = applyFaults(plan, o);
  for (std::size_t i = 0; i < plan.schedule.size(); ++i)
    EXPECT_EQ(again.schedule[i].trajectory.endTime(), slowed.schedule[i].trajectory.endTime());
}

TEST(Faults, BadValuesAreInputErrors) {
  Plan plan;
  plan.schedule.push_back({"a", kLine, {}});
  auto with = [&](auto edit) {
    SimOptions o;
    edit(o);
    return [&plan, o] { applyFaults(plan, o); };
  };
  EXPECT_THROW(with([](SimOptions& o) { o.delays = {{1, 0, 1}}; })(), InputError);
  EXPECT_THROW(with([](SimOptions& o) { o.delays = {{0, -1, 1}}; })(), InputError);
  EXPECT_THROW(with([](SimOptions& o) { o.delays = {{0, 1, -1}}; })(), InputError);
  EXPECT_THROW(with([](SimOptions& o) { o.slowdown = Slowdown{1.5, 2, 1}; })(), InputError);
  EXPECT_THROW(with([](SimOptions& o) { o.slowdown = Slowdown{0.5, 0.5, 1}; })(), InputError);
  EXPECT_NO_THROW(with([](SimOptions& o) { o.delays = {{0, 1, 1}}; })());
}

}  // namespace
}  // namespace wfsim::sim

#include <gtest/gtest.h>

#include "wfsim/collision.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/validator.hpp"

namespace wfsim {
namespace {

Scenario openScenario(int w, int h, std::vector<std::pair<Cell, Cell>> endpoints) {
  Scenario s;
  s.map = GridMap(w, h);
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    s.agents.push_back({"a" + std::to_string(i), endpoints[i].first, endpoints[i].second});
  }
  return s;
}

Plan planOf(const Scenario& s, std::vector<std::vector<Waypoint>> paths) {
  Plan plan;
  for (std::size_t i = 0; i < paths.size(); ++i)
    plan.schedule.push_back({s.agents[i].name, {paths[i]}, {}});
  return plan;
}

TEST(Validator, AcceptsAValidPlanAndRecomputesCosts) {
  const Scenario s = openScenario(5, 5, {{{0, 0}, {4, 0}}, {{0, 4}, {4, 4}}});
  Plan p = planOf(
      s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(0, 4)}, {2, Vec2(0, 4)}, {6, Vec2(4, 4)}}});
  p.stats.set("flowtime", 10.0);
  const ValidationReport r = validatePlan(s, p);
  EXPECT_TRUE(r.valid());
  EXPECT_DOUBLE_EQ(r.flowtime, 10.0);
  EXPECT_DOUBLE_EQ(r.makespan, 6.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Validator, ReportsHeadOnCollisionWithTimeAndDepth) {
  const Scenario s = openScenario(5, 1, {{{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}});
  const Plan p =
      planOf(s, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(4, 0)}, {4, Vec2(0, 0)}}});
  const ValidationReport r = validatePlan(s, p);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_NEAR(r.conflicts[0].t, (4.0 - 2 * kDefaultRadius) / 2.0, 1e-5);
  EXPECT_NEAR(r.conflicts[0].depth, 2 * kDefaultRadius, 1e-9);
}

TEST(Validator, FlagsWrongEndpointsSpeedTimeAndWalls) {
  Scenario s = openScenario(5, 3, {{{0, 0}, {4, 0}}});
  s.map.setBlocked({2, 1}, true);
  EXPECT_FALSE(
      validatePlan(s, planOf(s, {{{0, Vec2(0, 0)}, {1, Vec2(4, 0)}}})).errors.empty());  // speed
  EXPECT_FALSE(
      validatePlan(s, planOf(s, {{{0, Vec2(0, 0)}, {5, Vec2(3, 0)}}})).errors.empty());  // goal
  EXPECT_FALSE(validatePlan(s, planOf(s, {{{0, Vec2(0, 0)}, {-1, Vec2(0, 0)}, {5, Vec2(4, 0)}}}))
                   .errors.empty());
  // Cutting the corner of the blocked cell (2, 1) on the way from (0, 0) to (4, 2).
  Scenario t = openScenario(5, 3, {{{0, 0}, {4, 2}}});
  t.map.setBlocked({2, 1}, true);
  const ValidationReport r = validatePlan(t, planOf(t, {{{0, Vec2(0, 0)}, {5, Vec2(4, 2)}}}));
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].b, -1);
  // Leaving the map.
  const ValidationReport out =
      validatePlan(s, planOf(s, {{{0, Vec2(0, 0)}, {1, Vec2(0, -0.5)}, {7, Vec2(4, 0)}}}));
  EXPECT_FALSE(out.conflicts.empty());
}

// Random plans on an open map: the bucketed validator finds exactly the pairs that the all-pairs
// exact test finds.
TEST(Validator, BucketingMissesNoPair) {
  Rng rng(2024);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 25;
    Scenario s;
    s.map = GridMap(20, 20);
    Plan plan;
    for (int i = 0; i < n; ++i) {
      Trajectory tr;
      double t = 0.0;
      Vec2 p(rng.below(20), rng.below(20));
      tr.points.push_back({t, p});
      for (int k = 0; k < 8; ++k) {
        const Vec2 q(std::clamp(p.x() + rng.uniform(-3, 3), 0.0, 19.0),
                     std::clamp(p.y() + rng.uniform(-3, 3), 0.0, 19.0));
        t += (q - p).norm() + rng.uniform(0, 2);
        tr.points.push_back({t, q});
        p = q;
      }
      Agent a{"a" + std::to_string(i), {0, 0}, {0, 0}};
      s.agents.push_back(a);
      plan.schedule.push_back({a.name, tr, {}});
    }
    const ValidationReport r = validatePlan(s, plan);
    int expected = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        expected += firstContact(plan.schedule[i].trajectory, kDefaultRadius,
                                 plan.schedule[j].trajectory, kDefaultRadius)
                        .has_value();
      }
    }
    EXPECT_EQ(static_cast<int>(r.conflicts.size()), expected);
  }
}

}  // namespace
}  // namespace wfsim

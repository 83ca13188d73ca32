#include <gtest/gtest.h>

#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"

namespace wfsim {
namespace {

TEST(PlanIo, RoundTripIsExact) {
  Plan plan;
  plan.stats.set("algorithm", std::string("c-repair"));
  plan.stats.set("solved", true);
  plan.stats.set("waits", 12LL);
  plan.stats.set("runtime", 0.1 + 0.2);
  AgentPlan a;
  a.name = "agent0";
  a.trajectory.points = {
      {0.0, Vec2(1, 2)}, {1.0 / 3.0, Vec2(1.0 + 1.0 / 3.0, 2)}, {7.25, Vec2(5, 2)}};
  a.stats.set("waits", 3LL);
  plan.schedule.push_back(a);
  testing::TempDir dir;
  writePlanFile(dir / "p.yaml", plan);
  const Plan back = readPlanFile(dir / "p.yaml");
  ASSERT_EQ(back.schedule.size(), 1u);
  EXPECT_EQ(back.schedule[0].name, "agent0");
  ASSERT_EQ(back.schedule[0].trajectory.points.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.schedule[0].trajectory.points[i].t, a.trajectory.points[i].t);
    EXPECT_EQ(back.schedule[0].trajectory.points[i].p, a.trajectory.points[i].p);
  }
  EXPECT_EQ(std::get<std::string>(*back.stats.find("algorithm")), "c-repair");
  EXPECT_EQ(std::get<bool>(*back.stats.find("solved")), true);
  EXPECT_EQ(std::get<long long>(*back.stats.find("waits")), 12);
  EXPECT_EQ(back.stats.number("runtime"), 0.1 + 0.2);
  EXPECT_EQ(back.schedule[0].stats.number("waits"), 3.0);
}

TEST(PlanIo, FlowtimeCountsTheLastArrival) {
  Plan plan;
  AgentPlan a;
  a.name = "a";
  // Leaves the goal and comes back: arrival is the second visit, trailing waits excluded.
  a.trajectory.points = {
      {0, Vec2(0, 0)}, {1, Vec2(1, 0)}, {2, Vec2(0, 0)}, {3, Vec2(1, 0)}, {9, Vec2(1, 0)}};
  plan.schedule.push_back(a);
  EXPECT_DOUBLE_EQ(flowtimeOf(plan), 3.0);
  EXPECT_DOUBLE_EQ(makespanOf(plan), 3.0);
}

TEST(PlanIo, NoHalfWrittenFileOnFailure) {
  testing::TempDir dir;
  Plan plan;
  EXPECT_THROW(writePlanFile(dir / "missing-dir" / "p.yaml", plan), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing-dir"));
}

}  // namespace
}  // namespace wfsim

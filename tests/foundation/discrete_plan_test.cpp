// Discrete plans of other tools: the common text and lacam3's log read back what was written, a
// unit-time wfsim plan converts to the same cells it was made of, and the shared BTPG plans
// convert to valid wfsim plans and back to the same bytes.

#include <gtest/gtest.h>

#include <sstream>

#include "test_util.hpp"
#include "wfsim/discrete_plan.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/validator.hpp"

namespace wfsim {
namespace {

// Random walks on an open map with some blocked cells: cells and steps the readers must accept.
DiscretePlan randomWalks(Rng& rng, const GridMap& map, int agents) {
  DiscretePlan plan;
  for (int a = 0; a < agents; ++a) {
    std::vector<Cell>& path = plan.paths.emplace_back();
    Cell c;
    do {
      c = {static_cast<int>(rng.below(map.width())), static_cast<int>(rng.below(map.height()))};
    } while (map.blocked(c));
    path.push_back(c);
    const int steps = static_cast<int>(rng.below(30));
    for (int s = 0; s < steps; ++s) {
      static const Cell moves[5] = {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      const Cell m = moves[rng.below(5)];
      const Cell n{c.x + m.x, c.y + m.y};
      if (map.free(n)) c = n;
      path.push_back(c);
    }
  }
  return plan;
}

GridMap mapWithWalls(Rng& rng) {
  GridMap map(12, 9);
  for (int k = 0; k < 15; ++k) {
    map.setBlocked({static_cast<int>(rng.below(12)), static_cast<int>(rng.below(9))}, true);
  }
  return map;
}

TEST(DiscretePlan, BothTextsReadBackWhatWasWritten) {
  Rng rng(5);
  for (int round = 0; round < 20; ++round) {
    const GridMap map = mapWithWalls(rng);
    const DiscretePlan plan = randomWalks(rng, map, 1 + static_cast<int>(rng.below(6)));
    std::ostringstream lines;
    writeAgentLines(lines, plan);
    EXPECT_EQ(parseDiscretePlan(lines.str(), "p.txt", map).paths, plan.paths);
    std::ostringstream log;
    writeLacamLog(log, plan, map, "m.map", "test", 1.5);
    // lacam3's log holds every agent to the last step: the same paths, padded with their goals.
    const DiscretePlan padded = parseDiscretePlan(log.str(), "p.log", map);
    ASSERT_EQ(padded.paths.size(), plan.paths.size());
    for (std::size_t a = 0; a < plan.paths.size(); ++a) {
      const auto& p = padded.paths[a];
      ASSERT_GE(p.size(), plan.paths[a].size());
      EXPECT_TRUE(std::equal(plan.paths[a].begin(), plan.paths[a].end(), p.begin()));
      for (std::size_t t = plan.paths[a].size(); t < p.size(); ++t) {
        EXPECT_EQ(p[t], plan.paths[a].back());
      }
    }
  }
}

TEST(DiscretePlan, UnitTimePlanConvertsBackToItsCells) {
  Rng rng(9);
  for (int round = 0; round < 20; ++round) {
    const GridMap map = mapWithWalls(rng);
    DiscretePlan plan = randomWalks(rng, map, 1 + static_cast<int>(rng.below(6)));
    // Trailing waits at the end of a path are not part of a plan (a robot rests there anyway).
    for (auto& p : plan.paths) {
      while (p.size() > 1 && p[p.size() - 2] == p.back()) p.pop_back();
    }
    const Scenario s = scenarioOfDiscretePlan(plan, map, "m.map");
    const Plan wfsimPlan = planOfDiscretePlan(plan, s);
    EXPECT_EQ(discretePlanOf(wfsimPlan, &map, "p.yaml").paths, plan.paths);
    // The statistics are those of the plan: arrivals, not path lengths.
    double flowtime = 0.0;
    for (const auto& p : plan.paths) flowtime += static_cast<double>(p.size() - 1);
    EXPECT_DOUBLE_EQ(wfsimPlan.stats.number("flowtime"), flowtime);
  }
}

TEST(DiscretePlan, NoUnitTimePlanIsRefusedNamingTheAgentAndWaypoint) {
  Plan plan;
  AgentPlan a;
  a.name = "r1";
  a.trajectory.points = {{0.0, Vec2(0, 0)}, {std::sqrt(2.0), Vec2(1, 1)}};
  plan.schedule.push_back(a);
  try {
    discretePlanOf(plan, nullptr, "p.yaml");
    FAIL() << "accepted an any-angle move";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml: agent 'r1', waypoint 2"), std::string::npos)
        << e.what();
  }
  plan.schedule[0].trajectory.points = {{0.0, Vec2(0, 0)}, {1.0, Vec2(2, 0)}};
  EXPECT_THROW(discretePlanOf(plan, nullptr, "p.yaml"), InputError);  // two cells in one step
  plan.schedule[0].trajectory.points = {{0.0, Vec2(0, 0)}, {3.0, Vec2(2, 0)}};
  EXPECT_THROW(discretePlanOf(plan, nullptr, "p.yaml"), InputError);  // slower than a cell a step
  plan.schedule[0].trajectory.points = {{0.0, Vec2(0, 0)}, {2.0, Vec2(0, 0)}, {4.0, Vec2(2, 0)}};
  EXPECT_EQ(discretePlanOf(plan, nullptr, "p.yaml").paths[0],
            (std::vector<Cell>{{0, 0}, {0, 0}, {0, 0}, {1, 0}, {2, 0}}));
}

// The published plans of BTPG (../shared/execution-plans/btpg): valid wfsim plans, written back
// byte for byte.
TEST(DiscretePlan, SharedBtpgPlansConvertToValidPlansAndBack) {
  const auto shared = testing::sourceDir().parent_path() / "shared" / "execution-plans" / "btpg";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << shared << " is absent";
  const auto maps = testing::sourceDir().parent_path() / "shared" / "maps";
  int converted = 0;
  for (const char* name : {"warehouse-10-20-10-2-1", "random-32-32-20"}) {
    const GridMap map = loadMovingAiMap(maps / (std::string(name) + ".map"));
    const auto plan =
        shared / (std::string(name) + ".map") / (std::string(name) + "-random-1.scen") / "45.txt";
    const std::string text = testing::readText(plan);
    const DiscretePlan cells = parseDiscretePlan(text, plan.string(), map);
    const Scenario s = scenarioOfDiscretePlan(cells, map, name);
    const Plan p = planOfDiscretePlan(cells, s);
    const ValidationReport report = validatePlan(s, p);
    EXPECT_TRUE(report.valid()) << name << ": " << report.conflicts.size() << " conflicts";
    std::ostringstream back;
    writeAgentLines(back, discretePlanOf(p, &map, "p.yaml"));
    EXPECT_EQ(back.str(), text) << name;
    ++converted;
  }
  EXPECT_EQ(converted, 2);
}

}  // namespace
}  // namespace wfsim

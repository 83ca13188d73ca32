#include <gtest/gtest.h>

#include <deque>

#include "discrete/distance_table.hpp"
#include "oracle.hpp"
#include "random_motion.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

TEST(Lacam, ValidOnRandomWellFormedInstancesAndDeterministic) {
  Rng rng(7);
  int planned = 0;
  for (int k = 0; k < 12; ++k) {
    const GridMap map = testing::randomMap(rng, 12, 10, 0.15);
    Scenario s;
    try {
      s = generateWellFormed(map, "", 4 + k, 100 + k, Layout::kRandom);
    } catch (const std::exception&) {
      continue;  // the map cannot hold that many
    }
    const Evaluation e = runPlanner("lacam", s, 30.0);
    ASSERT_TRUE(e.status.solved()) << e.status.message;
    const ValidationReport r = validatePlan(s, e.plan);
    EXPECT_TRUE(r.valid()) << (r.conflicts.empty() ? "" : describe(r.conflicts[0], s));
    EXPECT_LE(testing::sampledCheck(s, e.plan).worstDepth, 1e-6);
    const Evaluation again = runPlanner("lacam", s, 30.0);
    EXPECT_EQ(e.plan.stats.number("flowtime"), again.plan.stats.number("flowtime"));
    ++planned;
  }
  EXPECT_GT(planned, 6);
}

// Every declared switch away from its default still gives valid plans, the same for a seed.
TEST(Lacam, ParametersKeepThePlansValid) {
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"scatter", "off"},           {"swap", "off"},
      {"pibt_runs", "1"},           {"scatter_margin", "0"},
      {"restart_probability", "1"}, {"scatter_time_limit", "1e-9"}};
  Rng rng(11);
  const GridMap map = testing::randomMap(rng, 14, 10, 0.15);
  const Scenario s = generateWellFormed(map, "", 14, 5, Layout::kRandom);
  auto planner = makePlanner("lacam");
  for (const auto& [key, value] : settings) {
    ParamValues params = defaultParams("lacam");
    params.set(key, value);
    const Evaluation e = runPlanner(*planner, s, params, 30.0);
    ASSERT_TRUE(e.status.solved()) << key << "=" << value << ": " << e.status.message;
    EXPECT_TRUE(validatePlan(s, e.plan).valid()) << key << "=" << value;
    EXPECT_LE(testing::sampledCheck(s, e.plan).worstDepth, 1e-6) << key << "=" << value;
    EXPECT_NE(e.plan.stats.find(key), nullptr) << key;  // recorded in the plan
    const Evaluation again = runPlanner(*planner, s, params, 30.0);
    EXPECT_EQ(e.plan.stats.number("flowtime"), again.plan.stats.number("flowtime"));
  }
}

TEST(Lacam, StopsAtTheTimeLimit) {
  const Scenario s = generateWellFormed(GridMap(64, 64), "", 1000, 1, Layout::kRandom);
  const Evaluation e = runPlanner("lacam", s, 1e-3);
  EXPECT_EQ(e.status.kind, StatusKind::kTimeLimit);
}

TEST(DistanceTable, RowsEqualAPlainBreadthFirstSearch) {
  Rng rng(3);
  for (int k = 0; k < 5; ++k) {
    const GridMap map = testing::randomMap(rng, 15, 11, 0.25);
    const discrete::GridGraph graph(map);
    std::vector<int> goals;
    for (int c = 0; c < map.cellCount(); c += 7) {
      if (map.free(map.cellAt(c))) goals.push_back(c);
    }
    discrete::DistanceTable table(graph, goals);
    EXPECT_EQ(table.bytes(), 0.0);  // lazy: nothing built yet
    for (int i = 0; i < table.rows(); ++i) {
      std::vector<int> d(map.cellCount(), -1);
      std::deque<Cell> q{map.cellAt(goals[i])};
      d[goals[i]] = 0;
      while (!q.empty()) {
        const Cell c = q.front();
        q.pop_front();
        for (Cell n :
             {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
          if (!map.free(n) || d[map.index(n)] >= 0) continue;
          d[map.index(n)] = d[map.index(c)] + 1;
          q.push_back(n);
        }
      }
      EXPECT_EQ(table.row(i), d);
    }
  }
}

}  // namespace
}  // namespace wfsim

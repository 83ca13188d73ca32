#include <gtest/gtest.h>

#include <sstream>

#include "oracle.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/grid_search.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

bool solved(const Plan& p) {
  const StatValue* v = p.stats.find("solved");
  return v && std::get<bool>(*v);
}

// A small random map: open grid with scattered obstacles that leave it connected.
GridMap randomMap(Rng& rng, int w, int h, double density) {
  for (;;) {
    GridMap map(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (rng.uniform() < density) map.setBlocked({x, y}, true);
      }
    }
    // Keep it only if the free cells are one component.
    Cell first{-1, -1};
    for (int i = 0; i < map.cellCount() && first.x < 0; ++i) {
      if (map.free(map.cellAt(i))) first = map.cellAt(i);
    }
    const auto dist = bfsDistances(map, first);
    bool connected = true;
    for (int i = 0; i < map.cellCount(); ++i)
      connected &= map.blocked(map.cellAt(i)) || dist[i] >= 0;
    if (connected) return map;
  }
}

// The sweep the issue asks for, at CI size: both maps, N = 50..250, a few seeds.
class RepairSweep : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RepairSweep, EveryInstanceSolvedAndValid) {
  const auto& [mapName, n] = GetParam();
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / mapName);
  const int seeds = testing::sanitized() ? 1 : 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = generateWellFormed(map, mapName, n, seed, Layout::kRandom);
    for (const char* algo : {"c-repair", "aa-repair"}) {
      PlannerOptions options;
      Plan plan = makePlanner(algo)->solve(s, options);
      ASSERT_TRUE(solved(plan)) << algo << " seed " << seed;
      const ValidationReport r = validatePlan(s, plan);
      EXPECT_TRUE(r.valid()) << algo << " seed " << seed << ": "
                             << (r.conflicts.empty() ? "" : describe(r.conflicts[0], s));
      EXPECT_TRUE(r.warnings.empty());
      EXPECT_GE(plan.stats.number("flowtime_ratio"), algo[0] == 'a' ? 0.7 : 1.0 - 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothMaps, RepairSweep,
                         ::testing::Combine(::testing::Values("empty-64-64.map",
                                                              "warehouse-70x46.map"),
                                            ::testing::Values(50, 100, 150, 200, 250)));

// Small random well-formed instances: the validator and the dense sampled oracle agree there is
// no collision, for every delta; the naive plan is valid and never cheaper.
TEST(Repair, RandomSmallInstancesAgainstTheSampledOracle) {
  Rng rng(31337);
  const int trials = testing::sanitized() ? 6 : 25;
  int ran = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const GridMap map = randomMap(rng, 10 + static_cast<int>(rng.below(6)),
                                  8 + static_cast<int>(rng.below(6)), 0.15);
    Scenario s;
    try {
      s = generateWellFormed(map, "", 4 + static_cast<int>(rng.below(8)), rng.next(),
                             Layout::kRandom);
    } catch (const InputError&) {
      continue;  // too crowded for a well-formed instance
    }
    ++ran;
    Plan naive = makePlanner("naive")->solve(s, {});
    ASSERT_TRUE(solved(naive));
    EXPECT_TRUE(validatePlan(s, naive).valid()) << "naive, trial " << trial;
    for (const char* algo : {"c-repair", "aa-repair"}) {
      for (double delta : {1.0, 0.1, 0.01}) {
        PlannerOptions options;
        options.delta = delta;
        options.order = trial % 2 ? "random" : "fifo";
        options.seed = trial;
        Plan plan = makePlanner(algo)->solve(s, options);
        ASSERT_TRUE(solved(plan)) << algo << " delta " << delta << " trial " << trial;
        const ValidationReport r = validatePlan(s, plan);
        EXPECT_TRUE(r.valid()) << algo << " delta " << delta << " trial " << trial << ": "
                               << (r.conflicts.empty() ? "" : describe(r.conflicts[0], s));
        const testing::SampledReport o = testing::sampledCheck(s, plan);
        EXPECT_LT(o.worstDepth, 1e-4)
            << algo << " delta " << delta << " trial " << trial << ": " << o.where;
        if (algo[0] == 'c') {
          EXPECT_GE(naive.stats.number("flowtime") + 1e-9, plan.stats.number("flowtime"))
              << "naive cheaper than " << algo << " delta " << delta << " trial " << trial;
        }
      }
    }
  }
  EXPECT_GE(ran, trials * 2 / 3);
}

TEST(Repair, AnyAnglePathsAreShorterOnTheWarehouse) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "warehouse-70x46.map");
  const Scenario s = generateWellFormed(map, "w", 100, 4, Layout::kRandom);
  const Plan c = makePlanner("c-repair")->solve(s, {});
  const Plan aa = makePlanner("aa-repair")->solve(s, {});
  const double ratio = aa.stats.number("path_length") / c.stats.number("path_length");
  EXPECT_LT(ratio, 0.97);
  EXPECT_GT(ratio, 0.7);
}

TEST(Repair, SameInputSameOutput) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "empty-64-64.map");
  const Scenario s = generateWellFormed(map, "e", 80, 9, Layout::kRandom);
  auto text = [&](const char* algo) {
    PlannerOptions o;
    o.order = "random";
    o.seed = 5;
    Plan p = makePlanner(algo)->solve(s, o);
    p.stats.set("runtime", 0.0);
    p.stats.set("search_time", 0.0);
    p.stats.set("repair_time", 0.0);
    std::ostringstream out;
    writePlanYaml(out, p);
    return out.str();
  };
  EXPECT_EQ(text("aa-repair"), text("aa-repair"));
  EXPECT_EQ(text("c-repair"), text("c-repair"));
}

TEST(Repair, NotWellFormedFailsCleanlyNamingTheAgent) {
  // A corridor: b's goal sits between a's start and goal, so a has no path avoiding it.
  testing::TempDir dir;
  testing::writeText(dir / "s.yaml",
                     "map: {dimensions: [6, 1], obstacles: []}\n"
                     "agents:\n  - {name: a, start: [0, 0], goal: [5, 0]}\n  - {name: b, start: "
                     "[1, 0], goal: [3, 0]}\n");
  for (const char* algo : {"c-repair", "aa-repair", "naive"}) {
    const auto r = testing::runWfsim("plan " + (dir / "s.yaml").string() + " --algo " + algo);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("agent 'a'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("not well-formed"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

TEST(Repair, CliWritesAPlanThatValidates) {
  testing::TempDir dir;
  const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
  ASSERT_EQ(testing::runWfsim("generate --map " + map + " --agents 60 --seed 3 -o " +
                              (dir / "s.yaml").string())
                .exitCode,
            0);
  const auto plan =
      testing::runWfsim("plan " + (dir / "s.yaml").string() +
                        " --algo aa-repair --order shortest-first -o " + (dir / "p.yaml").string());
  ASSERT_EQ(plan.exitCode, 0) << plan.out;
  EXPECT_NE(plan.out.find("flowtime_ratio"), std::string::npos);
  const auto v =
      testing::runWfsim("validate " + (dir / "s.yaml").string() + " " + (dir / "p.yaml").string());
  EXPECT_EQ(v.exitCode, 0) << v.out;
  EXPECT_NE(v.out.find("valid: 60 agents"), std::string::npos) << v.out;
}

}  // namespace
}  // namespace wfsim

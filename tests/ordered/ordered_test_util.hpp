#pragma once

// The instances the ordered-execution tests share.

#include <functional>
#include <string>
#include <vector>

#include "../run_planner.hpp"
#include "../sim/sim_test_util.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::testing {

// Agent 0 drives along row 2 from x = 0 to 10; agent 1 goes down column 3, along row 4 and up
// column 7, so it crosses agent 0's path twice: first at (3, 2), where it passes first, then at
// (7, 2), where agent 0 passes first. Ordering the pair rather than the places would make the
// graph cyclic.
inline Scenario twoCrossings() {
  return openScenario(11, 5, {{{0, 2}, {10, 2}}, {{3, 0}, {7, 0}}});
}

inline Plan twoCrossingsPlan(const Scenario& s) {
  return planOf(s, {{{0, Vec2(0, 2)}, {0.5, Vec2(0, 2)}, {10.5, Vec2(10, 2)}},
                    {{0, Vec2(3, 0)}, {4, Vec2(3, 4)}, {8, Vec2(7, 4)}, {12, Vec2(7, 0)}}});
}

inline sim::SimOptions ordered(sim::Mode mode = sim::Mode::kDetect) {
  sim::SimOptions o;
  o.execution = sim::Execution::kOrdered;
  o.mode = mode;
  return o;
}

// An aisle one cell wide: row 1 of a width x 3 map, rows 0 and 2 blocked; the agents' starts and
// goals in it, of radius `radius` (0: the default).
inline Scenario aisle(int width, const std::vector<std::pair<Cell, Cell>>& ends,
                      double radius = 0) {
  Scenario s = openScenario(width, 3, ends);
  for (int x = 0; x < width; ++x) {
    s.map.setBlocked({x, 0}, true);
    s.map.setBlocked({x, 2}, true);
  }
  if (radius > 0)
    for (Agent& a : s.agents) a.radius = radius;
  return s;
}

// Random well-formed instances on pillar maps, each planned by every one of `algos`: calls
// visit(scenario, plan, "ALGO instance K") for each. The plans must be solved and valid.
inline void forEachRandomPlan(
    std::uint64_t seed, int instances, int width, int height, int agents, int scenarioSeed,
    const std::vector<std::string>& algos,
    const std::function<void(const Scenario&, const Plan&, const std::string&)>& visit) {
  Rng rng(seed);
  for (int inst = 0; inst < instances; ++inst) {
    const GridMap map = pillarMap(width, height, 0.6, rng);
    const Scenario s = generateWellFormed(map, "", agents, scenarioSeed + inst, Layout::kRandom);
    for (const std::string& algo : algos) {
      const Evaluation run = runAlgo(algo, s);
      const std::string what = algo + " instance " + std::to_string(inst);
      ASSERT_EQ(run.status.kind, StatusKind::kSolved) << what << ": " << run.status.message;
      visit(s, run.plan, what);
    }
  }
}

}  // namespace wfsim::testing

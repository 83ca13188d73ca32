#include "bench_run.hpp"

#include "bench_checks.hpp"

#include <chrono>
#include <exception>

#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::bench {

namespace {

Layout layoutOf(const std::string& name) {
  return name == "warehouse" ? Layout::kWarehouse : Layout::kRandom;
}

// A one-shot plan is first matched to its scenario's agents, by name and order.
void validateOneShotInto(Row& row, const Scenario& scenario, Plan& plan) {
  try {
    matchScheduleToScenario(plan, scenario, row.key.algorithm);
  } catch (const std::exception& e) {
    row.verdict = "invalid";
    row.message = joinMessages(row.message, std::string("validate: ") + e.what());
    return;
  }
  validateInto(row, scenario, plan);
}

}  // namespace

Row runOne(const RunKey& key, const LoadedMap& map, const RunSettings& settings) {
  Row row;
  row.key = key;
  Scenario scenario;
  try {
    scenario = generateWellFormed(map.map, map.file, key.agents, key.seed, layoutOf(key.layout));
  } catch (const std::exception& e) {
    row.message = std::string("generate: ") + e.what();
    return row;
  }
  Evaluation result;
  const auto start = std::chrono::steady_clock::now();
  try {
    // A fresh planner per run: no state is shared between runs or threads.
    auto planner = makePlanner(key.algorithm);
    const ParamValues params = cli::paramValuesFor(*planner, settings.params, true);
    result = runPlanner(*planner, scenario, params, settings.timeLimit);
  } catch (const std::exception& e) {
    row.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.runtime = row.wallTime;
    row.timeLimitHit = row.wallTime > settings.timeLimit;
    row.message = e.what();
    return row;
  }
  row.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Plan& plan = result.plan;
  row.runtime = result.runtime;
  row.lbFlowtime = result.lowerBounds.flowtime;
  row.lbMakespan = result.lowerBounds.makespan;
  row.solved = result.status.solved();
  row.timeLimitHit = result.status.kind == StatusKind::kTimeLimit;
  row.message = result.status.message;
  if (!row.solved) return row;

  row.flowtime = flowtimeOf(plan);
  row.makespan = makespanOf(plan);
  row.flowtimeRatio = plan.stats.number("flowtime_ratio");
  row.makespanRatio = plan.stats.number("makespan_ratio");
  validateOneShotInto(row, scenario, plan);
  if (settings.simulate) simulateInto(row, scenario, plan);
  return row;
}

}  // namespace wfsim::bench

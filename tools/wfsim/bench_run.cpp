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

// One execution of a solved plan into its row, as its case says.
void executeInto(Row& row, const Scenario& scenario, const Plan& plan) {
  const ExecutionCase& c = *row.executionCase;
  const bool ordered = c.execution == "ordered";
  if (ordered && row.verdict != "valid") {
    // Ordering keeps the plan's own separation; an invalid plan has none to keep.
    row.message = joinMessages(row.message, "simulate: ordered execution needs a valid plan");
    return;
  }
  const std::optional<sim::SimResult> r =
      simulateInto(row, scenario, plan, simOptionsOf(c, row.key.seed));
  if (!r) return;
  row.plannedFlowtime = r->plannedFlowtime;
  row.plannedMakespan = r->plannedMakespan;
  row.executedFlowtime = r->executedFlowtime;
  row.executedMakespan = r->executedMakespan;
  row.heldTime = r->heldTime;
  row.allReached = r->allReached;
  if (ordered) {
    row.dependencies = r->dependencies;
    row.graphBuildTime = r->graphBuildTime;
  }
}

// The run's one row, or its rows per case; a plan (solved) is executed in each.
std::vector<Row> rowsOf(Row row, const Scenario* scenario, const Plan* plan,
                        const RunSettings& settings, const std::vector<std::size_t>& cases) {
  if (settings.cases.empty()) return {std::move(row)};
  std::vector<Row> rows;
  for (std::size_t c : cases) {
    Row& r = rows.emplace_back(row);
    r.executionCase = settings.cases.at(c);
    if (scenario && plan) executeInto(r, *scenario, *plan);
  }
  return rows;
}

}  // namespace

sim::SimOptions simOptionsOf(const ExecutionCase& c, std::uint64_t instanceSeed) {
  sim::SimOptions options;
  options.mode = c.mode == "physical" ? sim::Mode::kPhysical : sim::Mode::kDetect;
  options.maxAccel = c.maxAccel;
  options.maxSpeed = c.maxSpeed;
  options.execution = c.execution == "ordered" ? sim::Execution::kOrdered : sim::Execution::kTimed;
  if (c.stalled) {
    options.stalls =
        sim::Stalls{c.stallProbability, c.stallMin, c.stallMax, c.stallSeed(instanceSeed)};
  }
  return options;
}

std::vector<Row> runOne(const RunKey& key, const Instances& instances, const RunSettings& settings,
                        const std::vector<std::size_t>& cases) {
  Row row;
  row.key = key;
  Scenario scenario;
  try {
    if (!key.scen.empty()) {
      // The first `agents` rows, as MovingAI users take them.
      const LoadedScen& scen = instances.scens.at(key.scen);
      row.key.map = scen.map;
      scenario = scen.scenario;
      scenario.agents.resize(static_cast<std::size_t>(key.agents));
    } else {
      const LoadedMap& map = instances.maps.at(key.map);
      scenario = generateWellFormed(map.map, map.file, key.agents, key.seed, layoutOf(key.layout));
    }
  } catch (const std::exception& e) {
    row.message = std::string("generate: ") + e.what();
    return rowsOf(std::move(row), nullptr, nullptr, settings, cases);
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
    return rowsOf(std::move(row), nullptr, nullptr, settings, cases);
  }
  row.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Plan& plan = result.plan;
  row.runtime = result.runtime;
  row.lbFlowtime = result.lowerBounds.flowtime;
  row.lbMakespan = result.lowerBounds.makespan;
  row.solved = result.status.solved();
  row.timeLimitHit = result.status.kind == StatusKind::kTimeLimit;
  row.message = result.status.message;
  if (!row.solved) return rowsOf(std::move(row), nullptr, nullptr, settings, cases);

  row.flowtime = flowtimeOf(plan);
  row.makespan = makespanOf(plan);
  row.flowtimeRatio = plan.stats.number("flowtime_ratio");
  row.makespanRatio = plan.stats.number("makespan_ratio");
  validateOneShotInto(row, scenario, plan);
  if (settings.cases.empty() && settings.simulate) simulateInto(row, scenario, plan);
  return rowsOf(std::move(row), &scenario, &plan, settings, cases);
}

}  // namespace wfsim::bench

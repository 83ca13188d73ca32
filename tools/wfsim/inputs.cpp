#include "inputs.hpp"

#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::cli {

void addInputOptions(CLI::App* sub, InputOptions& o, bool withPlan) {
  sub->add_option("scenario", o.scenario, "Scenario YAML, LoRR problem .json or MovingAI .scen")
      ->required();
  if (withPlan) sub->add_option("plan", o.plan, "Plan YAML")->required();
  sub->add_option("--agents", o.agents,
                  withPlan ? "The scenario's first N agents (default: as many as the plan records)"
                           : "Take only the first N agents (default: all)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--map", o.map,
                  "MovingAI .map to use instead of a .scen's map column (default: that column, "
                  "relative to the .scen)");
}

Scenario loadInputScenario(const InputOptions& o) {
  return loadScenario(o.scenario, o.agents, o.map);
}

PlanSource planSourceOf(const InputOptions& o, const Scenario& s) {
  return PlanSource{o.scenario, static_cast<int>(s.agents.size())};
}

namespace {

// The scenario rows a plan was made from: its `source`, or for an older plan of a .scen the
// `agents` statistic; 0 when neither says (take them all).
int recordedAgents(const Plan& plan, const std::string& scenarioPath) {
  if (plan.source.agents > 0) return plan.source.agents;
  if (std::filesystem::path(scenarioPath).extension() != ".scen") return 0;
  const double legacy = plan.stats.number("agents", 0.0);
  return legacy >= 1.0 && legacy <= 1e9 ? static_cast<int>(legacy) : 0;
}

}  // namespace

LoadedRun loadScenarioAndPlan(const InputOptions& o, bool requireShape) {
  LoadedRun run;
  run.plan = readPlanFile(o.plan);
  const int recorded = recordedAgents(run.plan, o.scenario);
  if (o.agents > 0 && run.plan.source.agents > 0 && o.agents != recorded) {
    throw InputError(o.plan, "source.agents records " + std::to_string(recorded) +
                                 " agents, but --agents asks for " + std::to_string(o.agents) +
                                 " (leave --agents out to take the plan's)");
  }
  if (o.agents > 0 || recorded == 0) {
    run.scenario = loadScenario(o.scenario, o.agents, o.map);
  } else {
    try {
      run.scenario = loadScenario(o.scenario, recorded, o.map);
    } catch (const InputError& e) {
      // The count came from the plan, so the plan is named too.
      throw InputError(
          o.plan, "source.agents records " + std::to_string(recorded) + " agents: " + e.what());
    }
  }
  matchScheduleToScenario(run.plan, run.scenario, o.plan);
  if (requireShape) {
    const std::vector<std::string> errors = scheduleErrors(run.scenario, run.plan);
    if (!errors.empty()) {
      throw InputError(o.plan,
                       "does not fit " + o.scenario + ": " + errors.front() +
                           (errors.size() > 1 ? " (and " + std::to_string(errors.size() - 1) +
                                                    " more; wfsim validate lists them)"
                                              : ""));
    }
  }
  return run;
}

ShownRun loadShownRun(const InputOptions& input, const std::string& simPath, std::ostream* note) {
  ShownRun run;
  LoadedRun loaded = loadScenarioAndPlan(input, true);
  run.scenario = std::move(loaded.scenario);
  run.plan = std::move(loaded.plan);
  run.planned = run.plan;
  if (simPath.empty()) return run;
  run.result = sim::readSimResultFile(simPath, run.scenario);
  const sim::SimResult& r = *run.result;
  // As simulate refuses a plan of another scenario: a result of another run is not drawn.
  if (const std::string problem = sim::resultMismatch(r, run.scenario, run.plan); !problem.empty())
    throw InputError(simPath, problem + ": not a run of " + input.scenario + " and " + input.plan +
                                  " (simulate them again)");
  if (!r.delays.empty() || r.slowdown || r.stalls || !r.executed.empty()) {
    run.plan = sim::executedReference(run.plan, r);
    if (note) {
      *note << "drawing the executed motion: " << r.delays.size() << " delay(s)"
            << (r.slowdown ? " and a slowdown" : "") << " from " << simPath << "\n";
    }
  }
  return run;
}

}  // namespace wfsim::cli

#include "inputs.hpp"

#include "wfsim/errors.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::cli {

void addInputOptions(CLI::App* sub, InputOptions& o, bool withPlan) {
  sub->add_option("scenario", o.scenario, "Scenario YAML or MovingAI .scen")->required();
  if (withPlan) sub->add_option("plan", o.plan, "Plan YAML")->required();
  sub->add_option("--agents", o.agents,
                  withPlan ? "A .scen's first N rows (default: as many as the plan records)"
                           : "Take only the first N agents (default: all)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--map", o.map,
                  "MovingAI .map to use instead of a .scen's map column (default: that column, "
                  "relative to the .scen)");
}

Scenario loadInputScenario(const InputOptions& o) {
  return loadScenario(o.scenario, o.agents, o.map);
}

LoadedRun loadScenarioAndPlan(const InputOptions& o, bool requireShape) {
  LoadedRun run;
  run.plan = readPlanFile(o.plan);
  int agents = o.agents;
  const bool scen = std::filesystem::path(o.scenario).extension() == ".scen";
  if (agents == 0 && scen) {
    const double recorded = run.plan.stats.number("agents", 0.0);
    if (recorded >= 1.0 && recorded <= 1e9) agents = static_cast<int>(recorded);
  }
  run.scenario = loadScenario(o.scenario, agents, o.map);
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

}  // namespace wfsim::cli

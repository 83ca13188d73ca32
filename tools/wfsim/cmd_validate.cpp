#include <iostream>

#include "commands.hpp"
#include "inputs.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::cli {

void addValidateCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Check a plan exactly: starts, goals, speed, walls, collisions");
  addInputOptions(sub, opt->input, true);
  sub->add_flag("-q,--quiet", opt->quiet, "Print only the verdict");
  registry.add(sub, [opt] {
    // A schedule that does not fit is reported here, as errors with exit 3, not refused.
    const LoadedRun run = loadScenarioAndPlan(opt->input, false);
    const Scenario& s = run.scenario;
    const Plan& plan = run.plan;
    const ValidationReport r = validatePlan(s, plan);
    if (!opt->quiet) {
      for (const std::string& e : r.errors) std::cout << "error: " << e << "\n";
      for (const Conflict& c : r.conflicts) std::cout << "conflict: " << describe(c, s) << "\n";
      for (const std::string& w : r.warnings) std::cout << "warning: " << w << "\n";
    }
    std::cout << (r.valid() ? "valid" : "invalid") << ": " << s.agents.size() << " agents, "
              << r.errors.size() << " errors, " << r.conflicts.size() << " conflicts, flowtime "
              << r.flowtime << ", makespan " << r.makespan << "\n";
    return r.valid() ? kExitOk : kExitConflict;
  });
}

}  // namespace wfsim::cli

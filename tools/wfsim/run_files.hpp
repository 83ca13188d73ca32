#pragma once

// Reading what `render` and `view` show: a scenario, its plan and optionally a simulation result.

#include <optional>
#include <ostream>
#include <string>

#include "inputs.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::cli {

struct ShownRun {
  Scenario scenario;
  Plan plan;  // in scenario order; as executed when the result has delays or a slowdown
  std::optional<sim::SimResult> result;
  const sim::SimResult* contacts() const { return result ? &*result : nullptr; }
};

// Loads the scenario and plan through the shared loader (a plan that does not fit the scenario is
// refused) and the simulation result (simPath may be empty). The robots are moved where the run
// moved them: its delays and slowdowns applied, which `note` is told in one line when given.
ShownRun loadShownRun(const InputOptions& input, const std::string& simPath, std::ostream* note);

}  // namespace wfsim::cli

#pragma once

// Reading what `render` and `view` show: a scenario, its plan and optionally a simulation result.

#include <optional>
#include <ostream>
#include <string>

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

// Loads the three files (simPath may be empty). The robots are moved where the run moved them:
// its delays and slowdowns applied, which `note` is told in one line when given.
ShownRun loadShownRun(const std::string& scenarioPath, const std::string& planPath,
                      const std::string& simPath, std::ostream* note);

}  // namespace wfsim::cli

#pragma once

// The one way every subcommand reads its scenario, plan and simulation result: the same --agents
// and --map flags, the same checks, the same messages.

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::cli {

struct InputOptions {
  std::string scenario;
  std::string plan;  // empty for commands without a plan
  int agents = 0;    // scenario rows to take; 0 = as the plan recorded, or all
  std::string map;   // replaces a .scen's map column
};

// Adds the positional scenario (and plan, when withPlan) and the --agents and --map flags.
void addInputOptions(CLI::App* sub, InputOptions& o, bool withPlan);

Scenario loadInputScenario(const InputOptions& o);

// What a plan made from `s`, read through `o`, records as its source (every producer of plans).
PlanSource planSourceOf(const InputOptions& o, const Scenario& s);

struct LoadedRun {
  Scenario scenario;
  Plan plan;  // ordered like the scenario's agents
};

// Reads the plan, then as many of the scenario's agents as --agents asks or, without it, as the
// plan's `source` records (a mismatch of the two is bad input), and matches the two. With
// requireShape, a schedule that does not fit the scenario (starts, goals, speeds, time order) is
// refused as bad input, naming the first problem.
LoadedRun loadScenarioAndPlan(const InputOptions& o, bool requireShape);

// What `render` and `view` show: the loaded run and optionally a simulation result.
struct ShownRun {
  Scenario scenario;
  Plan plan;     // in scenario order; as executed when the result has delays or a slowdown
  Plan planned;  // the plan as read, in scenario order
  std::optional<sim::SimResult> result;
  const sim::SimResult* contacts() const { return result ? &*result : nullptr; }
};

// Loads the run with requireShape and the simulation result (simPath may be empty). The robots are
// moved where the run moved them: its delays and slowdowns applied, which `note` is told in one
// line when given.
ShownRun loadShownRun(const InputOptions& input, const std::string& simPath, std::ostream* note);

}  // namespace wfsim::cli

#pragma once

// The one way every subcommand reads its scenario (and plan): the same --agents and --map flags,
// the same checks, the same messages.

#include <CLI/CLI.hpp>
#include <string>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::cli {

struct InputOptions {
  std::string scenario;
  std::string plan;  // empty for commands without a plan
  int agents = 0;    // .scen rows to take; 0 = as the plan recorded, or all
  std::string map;   // replaces a .scen's map column
};

// Adds the positional scenario (and plan, when withPlan) and the --agents and --map flags.
void addInputOptions(CLI::App* sub, InputOptions& o, bool withPlan);

Scenario loadInputScenario(const InputOptions& o);

struct LoadedRun {
  Scenario scenario;
  Plan plan;  // ordered like the scenario's agents
};

// Reads the plan, then the scenario (for a .scen without --agents, the number of rows the plan
// recorded), and matches the two. With requireShape, a schedule that does not fit the scenario
// (starts, goals, speeds, time order) is refused as bad input, naming the first problem.
LoadedRun loadScenarioAndPlan(const InputOptions& o, bool requireShape);

}  // namespace wfsim::cli

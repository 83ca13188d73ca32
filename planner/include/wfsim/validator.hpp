#pragma once

#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

struct Conflict {
  int a = -1;  // agent indices in scenario order
  int b = -1;  // -1 for a wall conflict
  double t = 0.0;
  Vec2 pa = Vec2::Zero();
  Vec2 pb = Vec2::Zero();
  double depth = 0.0;
};

struct ValidationReport {
  std::vector<std::string> errors;  // malformed schedule: wrong start or goal, time going back, ...
  std::vector<Conflict> conflicts;  // agent-agent and agent-wall overlaps
  std::vector<std::string> warnings;  // statistics that disagree with the schedule
  double flowtime = 0.0;
  double makespan = 0.0;
  bool valid() const { return errors.empty() && conflicts.empty(); }
};

// Exact check of a plan against its scenario. The schedule must already be in scenario order
// (matchScheduleToScenario).
ValidationReport validatePlan(const Scenario& scenario, const Plan& plan);

// The schedule's shape alone, as validatePlan reports it: each agent starts at t = 0 on its start,
// ends on its goal, never goes back in time nor above its speed, and stays near the map.
std::vector<std::string> scheduleErrors(const Scenario& scenario, const Plan& plan);

std::string describe(const Conflict& conflict, const Scenario& scenario);

}  // namespace wfsim

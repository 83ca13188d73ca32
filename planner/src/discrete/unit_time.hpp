#pragma once

// Unit-time plans on the grid graph: what every discrete planner shares between its search and
// the continuous plan format.

#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim::discrete {

// Unit time with vertex and swap conflicts forbidden keeps discs apart only up to this radius:
// two agents turning a corner one behind the other come within sqrt(2)/2 of each other.
inline constexpr double kMaxRadius = kDefaultRadius + 1e-12;

// Empty when `planner` (its name, for the message) can plan every agent in unit time: equal
// speeds and radii up to kMaxRadius; otherwise one line naming the agent.
std::string checkAgents(const Scenario& scenario, const std::string& planner);

// The trajectory visiting cells[t] at time t * step, its straight runs and waits merged.
Trajectory unitTimeTrajectory(const std::vector<int>& cells, const GridMap& map, double step);

// Seconds per step: the agents' common speed's inverse.
inline double stepOf(const Scenario& scenario) {
  return scenario.agents.empty() ? 1.0 : 1.0 / scenario.agents.front().speed;
}

// The plan of a discrete solution: agent a follows the cells *paths[a], one step each.
Plan unitTimePlan(const Scenario& scenario, const std::vector<const std::vector<int>*>& paths);

// What a discrete planner's solve() returns for a search that ended in `status`: the plan of
// `paths` when solved, an empty plan otherwise.
PlannerResult unitTimeResult(const Scenario& scenario, PlannerStatus status,
                             const std::vector<const std::vector<int>*>& paths);

}  // namespace wfsim::discrete

#include "discrete/unit_time.hpp"

#include <sstream>
#include <utility>

namespace wfsim::discrete {

std::string checkAgents(const Scenario& scenario, const std::string& planner) {
  const std::vector<Agent>& agents = scenario.agents;
  for (const Agent& a : agents) {
    if (a.speed != agents.front().speed) {
      std::ostringstream msg;
      msg << planner << " needs equal speeds: agent '" << agents.front().name << "' has "
          << agents.front().speed << ", agent '" << a.name << "' has " << a.speed;
      return msg.str();
    }
    if (a.radius > kMaxRadius) {
      std::ostringstream msg;
      msg << planner << " keeps agents apart only for radii up to sqrt(2)/4; agent '" << a.name
          << "' has radius " << a.radius;
      return msg.str();
    }
  }
  return "";
}

Trajectory unitTimeTrajectory(const std::vector<int>& cells, const GridMap& map, double step) {
  Trajectory trajectory;
  trajectory.points.reserve(cells.size());
  for (std::size_t t = 0; t < cells.size(); ++t) {
    trajectory.points.push_back({static_cast<double>(t) * step, centerOf(map.cellAt(cells[t]))});
  }
  trajectory.simplify();
  return trajectory;
}

Plan unitTimePlan(const Scenario& scenario, const std::vector<const std::vector<int>*>& paths) {
  const double step = stepOf(scenario);
  Plan plan;
  for (std::size_t a = 0; a < scenario.agents.size(); ++a) {
    AgentPlan ap;
    ap.name = scenario.agents[a].name;
    ap.trajectory = unitTimeTrajectory(*paths[a], scenario.map, step);
    plan.schedule.push_back(std::move(ap));
  }
  return plan;
}

PlannerResult unitTimeResult(const Scenario& scenario, PlannerStatus status,
                             const std::vector<const std::vector<int>*>& paths) {
  // Built here rather than by failure(), so that this file needs no planner code (the fuzz
  // targets link it for the discrete plan readers).
  if (!status.solved()) return {std::move(status), Plan{}};
  return {std::move(status), unitTimePlan(scenario, paths)};
}

}  // namespace wfsim::discrete

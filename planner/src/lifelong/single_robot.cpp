#include "single_robot.hpp"

#include "../repair/wait_adjust.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::lifelong {

SingleRobotPlanner::SingleRobotPlanner(const GridMap& map, const std::string& name, double delta)
    : map_(map),
      repair_(name == "c-repair" || name == "aa-repair"),
      anyAngle_(name == "aa-repair" || name == "aa-sipp"),
      delta_(delta),
      search_(map),
      space_(map),
      sipp_(map, name == "aa-sipp"),
      reserved_(map) {
  if (name != "c-repair" && name != "aa-repair" && name != "c-sipp" && name != "aa-sipp") {
    throw InputError("--planner", "unknown planner '" + name +
                                      "' (one of c-repair, aa-repair, c-sipp, aa-sipp)");
  }
}

bool SingleRobotPlanner::plan(const Agent& agent, Cell from, double startTime,
                              const std::vector<Cell>& goals, const MotionIndex& index,
                              std::vector<std::uint8_t>& endpoints, double occupantRadius,
                              double horizon, Leg& out, std::string& failure) {
  if (repair_) {
    return planRepair(agent, from, startTime, goals, index, endpoints, occupantRadius, horizon, out,
                      failure);
  }
  // Earliest arrival at each goal first; should a later leg find nothing from there, arrive at
  // every goal in its last, endless safe interval instead (then the robot may wait there as long
  // as it needs, so the next leg exists on a well-formed instance).
  if (planSipp(agent, from, startTime, goals, index, false, out)) return true;
  if (goals.size() > 1 && planSipp(agent, from, startTime, goals, index, true, out)) return true;
  failure = "agent '" + agent.name + "' found no trajectory from " + toString(from) +
            " at t = " + std::to_string(startTime) + " to " + toString(goals.back());
  return false;
}

bool SingleRobotPlanner::planRepair(const Agent& agent, Cell from, double startTime,
                                    const std::vector<Cell>& goals, const MotionIndex& index,
                                    std::vector<std::uint8_t>& endpoints, double occupantRadius,
                                    double horizon, Leg& out, std::string& failure) {
  // The egocentric path through every goal, avoiding the other endpoints.
  std::vector<std::uint8_t> saved;
  saved.push_back(endpoints[map_.index(from)]);
  endpoints[map_.index(from)] = 0;
  for (const Cell& g : goals) {
    saved.push_back(endpoints[map_.index(g)]);
    endpoints[map_.index(g)] = 0;
  }
  std::vector<Cell> path{from};
  std::vector<std::size_t> goalAt;  // index of each goal in `path`
  Cell at = from;
  for (const Cell& g : goals) {
    std::vector<Cell> leg = anyAngle_
                                ? search_.thetaStar(at, g, agent.radius, &endpoints, occupantRadius)
                                : search_.aStar(at, g, &endpoints);
    if (leg.empty()) {
      failure = "agent '" + agent.name + "' has no path from " + toString(at) + " to " +
                toString(g) + " that avoids the other endpoints";
      break;
    }
    path.insert(path.end(), leg.begin() + 1, leg.end());
    goalAt.push_back(path.size() - 1);
    at = g;
  }
  // Restore in reverse, so that a cell listed twice gets its first saved value back.
  std::size_t k = saved.size();
  for (auto g = goals.rbegin(); g != goals.rend(); ++g) endpoints[map_.index(*g)] = saved[--k];
  endpoints[map_.index(from)] = saved[0];
  if (goalAt.size() < goals.size()) return false;
  if (!waitAdjustPath(index, agent, path, startTime, delta_, horizon, out.trajectory, failure)) {
    return false;
  }
  // The trajectory has a waypoint at each path cell (and one more after each wait): the first
  // waypoint at a goal, after the previous goal's, is its arrival.
  out.reached.clear();
  std::size_t w = 0;
  for (std::size_t gi = 0; gi < goals.size(); ++gi) {
    const Vec2 p = centerOf(goals[gi]);
    while (w < out.trajectory.points.size() && out.trajectory.points[w].p != p) ++w;
    out.reached.push_back(w < out.trajectory.points.size() ? out.trajectory.points[w].t
                                                           : out.trajectory.endTime());
  }
  return true;
}

bool SingleRobotPlanner::planSipp(const Agent& agent, Cell from, double startTime,
                                  const std::vector<Cell>& goals, const MotionIndex& index,
                                  bool restAtEveryGoal, Leg& out) {
  const Deadline never(kInfinity);
  out.trajectory.points.clear();
  out.reached.clear();
  Cell at = from;
  double t = startTime;
  for (std::size_t gi = 0; gi < goals.size(); ++gi) {
    space_.reset(index, reserved_, agent.radius, agent.speed);
    space_.setStartTime(t);
    const bool last = gi + 1 == goals.size();
    sipp::SearchResult r = sipp_.runFrom(space_, at, t, goals[gi], last || restAtEveryGoal, never);
    if (r.status != sipp::SearchResult::Status::kFound) return false;
    auto& pts = out.trajectory.points;
    pts.insert(pts.end(), r.trajectory.points.begin() + (pts.empty() ? 0 : 1),
               r.trajectory.points.end());
    t = r.trajectory.endTime();
    out.reached.push_back(t);
    at = goals[gi];
  }
  return true;
}

Trajectory SingleRobotPlanner::indexed(const Trajectory& trajectory) const {
  if (!repair_ && anyAngle_) return sipp::densified(trajectory);
  return trajectory;
}

}  // namespace wfsim::lifelong

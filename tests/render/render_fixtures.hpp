#pragma once

// Small hand-made scenarios and plans for the render suite (no planner needed).

#include <string>
#include <vector>

#include "wfsim/lifelong.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::testing {

// A 10x6 map with a wall segment at (4, 1)..(4, 3); robot 0 drives along row 4 from (1, 4) to
// (8, 4), robot 1 waits at (1, 1) for two seconds and then goes to (3, 1).
inline Scenario smallScenario() {
  Scenario s;
  s.map = GridMap(10, 6);
  for (int y = 1; y <= 3; ++y) s.map.setBlocked({4, y}, true);
  s.agents.push_back({"agent0", {1, 4}, {8, 4}});
  s.agents.push_back({"agent1", {1, 1}, {3, 1}});
  return s;
}

inline AgentPlan straight(const std::string& name, std::vector<Waypoint> points) {
  AgentPlan a;
  a.name = name;
  a.trajectory.points = std::move(points);
  return a;
}

inline Plan smallPlan() {
  Plan p;
  p.stats.set("algorithm", std::string("hand-made"));
  p.schedule.push_back(straight("agent0", {{0, Vec2(1, 4)}, {7, Vec2(8, 4)}}));
  p.schedule.push_back(straight("agent1", {{0, Vec2(1, 1)}, {2, Vec2(1, 1)}, {4, Vec2(3, 1)}}));
  return p;
}

// Every agent straight from start to goal at unit speed, through walls if need be: enough to
// time the renderer, which does not check plans.
inline Plan straightLinePlan(const Scenario& s) {
  Plan p;
  p.stats.set("algorithm", std::string("straight-line"));
  for (const Agent& a : s.agents) {
    const Vec2 from = centerOf(a.start), to = centerOf(a.goal);
    p.schedule.push_back(straight(a.name, {{0, from}, {(to - from).norm() / a.speed, to}}));
  }
  return p;
}

// A lifelong run on the small map: robot 0 parks at (1, 4); task0 is released at 0.5, picked up
// at (3, 4) at t = 2 and delivered at (8, 4) at t = 7; task1 is released at 4 at (6, 1) and never
// picked up.
inline Scenario lifelongScenario() {
  Scenario s = smallScenario();
  s.agents.resize(1);
  s.agents[0].goal = s.agents[0].start;
  s.lifelong = true;
  s.parking = {{1, 4}};
  s.tasks.push_back({"task0", 0.5, {{3, 4}, {8, 4}}});
  s.tasks.push_back({"task1", 4.0, {{6, 1}, {8, 1}}});
  return s;
}

inline Plan lifelongPlan() {
  Plan p;
  p.stats.set("algorithm", std::string("hand-made"));
  p.schedule.push_back(straight("agent0", {{0, Vec2(1, 4)}, {2, Vec2(3, 4)}, {7, Vec2(8, 4)}}));
  return p;
}

inline std::vector<TaskRecord> lifelongLog(double delivered = 7.0) {
  std::vector<TaskRecord> log(2);
  log[0] = {0, 0.5, 0.5, {2.0, delivered}, 0.0, 0};
  log[1].task = 1;
  log[1].released = 4.0;
  return log;
}

}  // namespace wfsim::testing

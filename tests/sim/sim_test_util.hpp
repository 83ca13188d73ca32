#pragma once

// Scenarios, plans and an exact depth oracle shared by the simulator tests.

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "wfsim/collision.hpp"
#include "wfsim/grid_search.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim::testing {

inline Scenario openScenario(int w, int h, const std::vector<std::pair<Cell, Cell>>& endpoints) {
  Scenario s;
  s.map = GridMap(w, h);
  for (std::size_t i = 0; i < endpoints.size(); ++i)
    s.agents.push_back({"a" + std::to_string(i), endpoints[i].first, endpoints[i].second});
  return s;
}

inline Plan planOf(const Scenario& s, const std::vector<std::vector<Waypoint>>& paths) {
  Plan plan;
  for (std::size_t i = 0; i < paths.size(); ++i)
    plan.schedule.push_back({s.agents[i].name, {paths[i]}, {}});
  return plan;
}

// Agent 1 comes straight at agent 0, which rests at (0, 0), to a centre distance of reach -
// overlap at t = 2 (a sample time at any usual rate) and backs off again.
inline Plan approachPlan(const Scenario& s, double overlap) {
  const double closest = s.agents[0].radius + s.agents[1].radius - overlap;
  return planOf(s, {{{0, Vec2(0, 0)}},
                    {{0, Vec2(closest + 2, 0)}, {2, Vec2(closest, 0)}, {4, Vec2(closest + 2, 0)}}});
}

// Agent i waits at its start until `depart`, then follows `cells` at its speed.
inline Trajectory followCells(const Agent& agent, const std::vector<Cell>& cells, double depart) {
  Trajectory tr;
  tr.points.push_back({0.0, centerOf(cells.front())});
  double t = depart;
  if (depart > 0.0) tr.points.push_back({t, centerOf(cells.front())});
  for (std::size_t k = 1; k < cells.size(); ++k) {
    t += (centerOf(cells[k]) - centerOf(cells[k - 1])).norm() / agent.speed;
    tr.points.push_back({t, centerOf(cells[k])});
  }
  return tr;
}

// A valid plan for a well-formed scenario, independent of the planners: each agent follows an A*
// path that avoids the other endpoints and departs at the first multiple of `quantum` that is
// clear of the agents before it (at the latest when they have all arrived).
inline Plan shiftedPlan(const Scenario& s, double quantum) {
  GridSearch search(s.map);
  Plan plan;
  double allArrived = 0.0;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const Agent& a = s.agents[i];
    const auto mask = endpointMask(s, static_cast<int>(i));
    const std::vector<Cell> cells = search.aStar(a.start, a.goal, &mask);
    Trajectory tr;
    for (double depart = 0.0;; depart += quantum) {
      depart = std::min(depart, allArrived);
      tr = followCells(a, cells, depart);
      bool clear = true;
      for (std::size_t j = 0; j < i && clear; ++j) {
        clear = !firstContact(tr, a.radius, plan.schedule[j].trajectory, s.agents[j].radius);
      }
      if (clear || depart >= allArrived) break;
    }
    allArrived = std::max(allArrived, tr.arrivalTime());
    plan.schedule.push_back({a.name, tr, {}});
  }
  return plan;
}

// The deepest overlap of two trajectories over all time (each rests at its end forever).
inline double maxPairDepth(const Trajectory& a, double ra, const Trajectory& b, double rb) {
  const double horizon = std::max(a.endTime(), b.endTime()) + 1.0;
  double best = -kInfinity;
  for (const Motion& x : motionsOf(a, horizon)) {
    for (const Motion& y : motionsOf(b, horizon)) {
      const double lo = std::max(x.t0, y.t0), hi = std::min(x.t1, y.t1);
      if (lo > hi) continue;
      const Closest c = closestApproach(x.at(lo) - y.at(lo), x.v - y.v, 0.0, hi - lo);
      best = std::max(best, ra + rb - c.distance);
    }
  }
  return best;
}

// A map with random blocked cells anywhere (its free space need not be connected).
inline GridMap clutteredMap(int w, int h, double blockedShare, Rng& rng) {
  GridMap map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (rng.uniform() < blockedShare) map.setBlocked({x, y}, true);
    }
  }
  return map;
}

// Pillars at random on the cells with odd x and odd y: the even rows and columns stay free, so
// the free space is connected and the generator can draw well-formed instances.
inline GridMap pillarMap(int w, int h, double pillarShare, Rng& rng) {
  GridMap map(w, h);
  for (int y = 1; y < h; y += 2) {
    for (int x = 1; x < w; x += 2) {
      if (rng.uniform() < pillarShare) map.setBlocked({x, y}, true);
    }
  }
  return map;
}

// Plans written to a file need a statistics mapping to be read back.
inline Plan withStatistics(Plan plan) {
  plan.stats.set("algorithm", std::string("hand"));
  return plan;
}

}  // namespace wfsim::testing

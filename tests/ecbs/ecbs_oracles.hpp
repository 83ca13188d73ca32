#pragma once

// Independent oracles for the ECBS suite: a discrete conflict checker for plans and a joint-state
// Dijkstra for the optimal flowtime of two or three agents on tiny grids. Neither shares code
// with the planner.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::testing {

// Expands each trajectory into its cell at every step (step = 1 / speed) and checks: integer
// step times, cell-centre waypoints, unit 4-connected moves or waits over free cells, start and
// goal, and no two agents in one cell at one step or swapping cells, each agent resting at its
// goal forever after its last waypoint. Returns the problems found, empty when none.
inline std::string discreteCheck(const Scenario& s, const Plan& plan,
                                 std::vector<std::vector<Cell>>* cellsOut = nullptr) {
  std::ostringstream err;
  const std::size_t n = s.agents.size();
  if (plan.schedule.size() != n) return "schedule size differs from the agent count";
  std::vector<std::vector<Cell>> cells(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double step = 1.0 / s.agents[i].speed;
    const auto& pts = plan.schedule[i].trajectory.points;
    if (pts.empty()) return "agent without waypoints";
    auto toCell = [&](const Waypoint& w, Cell& c, long long& k) {
      const double kx = std::round(w.p.x()), ky = std::round(w.p.y()), kt = std::round(w.t / step);
      if (std::abs(kx - w.p.x()) > 1e-9 || std::abs(ky - w.p.y()) > 1e-9 ||
          std::abs(kt * step - w.t) > 1e-9) {
        return false;
      }
      c = {static_cast<int>(kx), static_cast<int>(ky)};
      k = static_cast<long long>(kt);
      return true;
    };
    Cell c;
    long long k = 0;
    if (!toCell(pts[0], c, k) || k != 0) err << "agent " << i << " does not start at t = 0\n";
    cells[i].push_back(c);
    for (std::size_t j = 1; j < pts.size(); ++j) {
      Cell d;
      long long kd = 0;
      if (!toCell(pts[j], d, kd)) {
        err << "agent " << i << " waypoint " << j << " off the lattice\n";
        break;
      }
      const long long steps = kd - static_cast<long long>(cells[i].size() - 1);
      const int dx = d.x - c.x, dy = d.y - c.y;
      const bool wait = dx == 0 && dy == 0;
      const bool straight = (dx == 0) != (dy == 0) && std::abs(dx + dy) == steps;
      if (steps <= 0 || !(wait || straight)) {
        err << "agent " << i << " segment " << j << " is not unit moves or a wait\n";
        break;
      }
      for (long long q = 1; q <= steps; ++q) {
        const Cell e = wait ? c
                            : Cell{c.x + static_cast<int>(dx / std::abs(dx + dy) * q),
                                   c.y + static_cast<int>(dy / std::abs(dx + dy) * q)};
        cells[i].push_back(e);
      }
      c = d;
    }
    for (const Cell& e : cells[i]) {
      if (s.map.blocked(e)) err << "agent " << i << " enters a blocked cell\n";
    }
    if (cells[i].front() != s.agents[i].start) err << "agent " << i << " wrong start\n";
    if (cells[i].back() != s.agents[i].goal) err << "agent " << i << " wrong goal\n";
  }
  std::size_t horizon = 0;
  for (const auto& c : cells) horizon = std::max(horizon, c.size());
  auto at = [&](std::size_t i, std::size_t t) {
    return cells[i][std::min(t, cells[i].size() - 1)];
  };
  for (std::size_t t = 0; t <= horizon; ++t) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (at(i, t) == at(j, t)) err << "vertex conflict " << i << "-" << j << " at " << t << "\n";
        if (at(i, t) != at(i, t + 1) && at(i, t) == at(j, t + 1) && at(i, t + 1) == at(j, t)) {
          err << "swap conflict " << i << "-" << j << " at " << t << "\n";
        }
      }
    }
  }
  if (cellsOut) *cellsOut = std::move(cells);
  return err.str();
}

// The optimal flowtime in steps by Dijkstra over joint states (every agent's cell and whether it
// has stopped at its goal for good); a step costs the number of agents not yet stopped. -1 when
// there is no solution. Meant for up to three agents on a few dozen cells.
inline long long bruteForceFlowtime(const Scenario& s) {
  const GridMap& map = s.map;
  const int k = static_cast<int>(s.agents.size());
  std::vector<int> freeCells, slot(map.cellCount(), -1);
  for (int c = 0; c < map.cellCount(); ++c) {
    if (map.free(map.cellAt(c))) {
      slot[c] = static_cast<int>(freeCells.size());
      freeCells.push_back(c);
    }
  }
  const int m = static_cast<int>(freeCells.size());
  long long states = 1 << k;
  for (int i = 0; i < k; ++i) states *= m;
  auto encode = [&](const std::vector<int>& pos, int done) {
    long long code = done;
    for (int i = 0; i < k; ++i) code = code * m + pos[i];
    return code;
  };
  auto decode = [&](long long code, std::vector<int>& pos) {
    for (int i = k - 1; i >= 0; --i) {
      pos[i] = static_cast<int>(code % m);
      code /= m;
    }
    return static_cast<int>(code);
  };
  std::vector<long long> dist(states, -1);
  using Item = std::pair<long long, long long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<int> pos(k), next(k), goal(k);
  for (int i = 0; i < k; ++i) {
    pos[i] = slot[map.index(s.agents[i].start)];
    goal[i] = slot[map.index(s.agents[i].goal)];
  }
  const long long source = encode(pos, 0);
  dist[source] = 0;
  queue.push({0, source});
  static constexpr int kDx[5] = {0, 1, -1, 0, 0};
  static constexpr int kDy[5] = {0, 0, 0, 1, -1};
  std::vector<int> moves(k);
  while (!queue.empty()) {
    const auto [d, code] = queue.top();
    queue.pop();
    if (d != dist[code]) continue;
    const int done = decode(code, pos);
    if (done == (1 << k) - 1) return d;
    auto relax = [&](long long to, long long cost) {
      if (dist[to] < 0 || dist[to] > cost) {
        dist[to] = cost;
        queue.push({cost, to});
      }
    };
    // Stopping for good at the goal costs nothing.
    for (int i = 0; i < k; ++i) {
      if (!(done >> i & 1) && pos[i] == goal[i]) relax(encode(pos, done | 1 << i), d);
    }
    const int active = k - __builtin_popcount(done);
    if (active == 0) continue;
    long long combos = 1;
    for (int i = 0; i < k; ++i) combos *= 5;
    for (long long combo = 0; combo < combos; ++combo) {
      long long rest = combo;
      bool ok = true;
      for (int i = 0; i < k && ok; ++i) {
        moves[i] = static_cast<int>(rest % 5);
        rest /= 5;
        if ((done >> i & 1) && moves[i] != 0) ok = false;
        const Cell c = map.cellAt(freeCells[pos[i]]);
        const Cell e{c.x + kDx[moves[i]], c.y + kDy[moves[i]]};
        if (map.blocked(e)) ok = false;
        if (ok) next[i] = slot[map.index(e)];
      }
      for (int i = 0; i < k && ok; ++i) {
        for (int j = i + 1; j < k && ok; ++j) {
          if (next[i] == next[j]) ok = false;
          if (next[i] == pos[j] && next[j] == pos[i] && pos[i] != pos[j]) ok = false;
        }
      }
      if (ok) relax(encode(next, done), d + active);
    }
  }
  return -1;
}

// A map with random obstacles and agents with distinct starts and distinct goals, each goal
// reachable from its start.
inline Scenario randomTinyScenario(Rng& rng, int width, int height, double obstacles, int agents) {
  for (;;) {
    Scenario s;
    s.map = GridMap(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        if (rng.uniform() < obstacles) s.map.setBlocked({x, y}, true);
      }
    }
    std::vector<int> freeCells;
    for (int c = 0; c < s.map.cellCount(); ++c) {
      if (s.map.free(s.map.cellAt(c))) freeCells.push_back(c);
    }
    if (static_cast<int>(freeCells.size()) < agents + 2) continue;
    std::vector<int> starts = freeCells, goals = freeCells;
    rng.shuffle(starts);
    rng.shuffle(goals);
    bool ok = true;
    for (int i = 0; i < agents && ok; ++i) {
      const Cell a = s.map.cellAt(starts[i]), b = s.map.cellAt(goals[i]);
      ok = bfsDistances(s.map, a)[s.map.index(b)] >= 0;
      s.agents.push_back({"a" + std::to_string(i), a, b});
    }
    if (ok) return s;
  }
}

}  // namespace wfsim::testing

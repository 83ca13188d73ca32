// The SIPP search evaluates its moves lazily; an eager Dijkstra over the same (cell, safe
// interval) states, written here from scratch, must arrive exactly as early.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <set>

#include "../../planner/src/sipp/sipp_search.hpp"
#include "random_motion.hpp"

namespace wfsim {
namespace {

// The earliest time the agent can reach the goal's endless interval, every move's earliest
// departure computed the moment the move is generated.
double eagerArrival(sipp::SafeIntervalSpace& space, Cell start, Cell goal) {
  const GridMap& map = space.map();
  const double duration = 1.0 / space.speed();
  std::map<int, double> g;
  std::set<int> closed;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto [s0, s1] = space.intervalsOf(map.index(start));
  if (s0 == s1 || space.interval(s0).lo > 0.0) return kInfinity;
  g[s0] = 0.0;
  open.push({0.0, s0});
  while (!open.empty()) {
    const auto [gs, s] = open.top();
    open.pop();
    if (!closed.insert(s).second) continue;
    const int cell = space.cellOf(s);
    const Interval here = space.interval(s);
    if (cell == map.index(goal) && std::isinf(here.hi)) return gs;
    const Cell c = map.cellAt(cell);
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + dx[k], c.y + dy[k]};
      if (map.blocked(n) || !space.moveClear(cell, map.index(n), true)) continue;
      const auto [first, last] = space.intervalsOf(map.index(n));
      for (int j = first; j < last; ++j) {
        const Interval there = space.interval(j);
        const double earliest = std::max(gs, there.lo - duration);
        const double latest = std::min(here.hi, there.hi - duration);
        if (earliest > latest) continue;
        const auto departure =
            space.earliestDeparture(cell, map.index(n), duration, earliest, latest);
        if (!departure) continue;
        const double arrival = *departure + duration;
        const auto known = g.find(j);
        if (known != g.end() && known->second <= arrival) continue;
        g[j] = arrival;
        open.push({arrival, j});
      }
    }
  }
  return kInfinity;
}

TEST(SippSearch, LazyCardinalSearchArrivesAsEarlyAsAnEagerOne) {
  Rng rng(2718);
  int delayed = 0, unreachable = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const GridMap map = testing::randomMap(rng, 9, 7, 0.15);
    MotionIndex index(map.width(), map.height());
    for (int k = 0; k < 7; ++k) {
      index.add(k, testing::randomTrajectory(rng, map), rng.uniform(0.2, 0.45));
    }
    const sipp::ReservedDiscs reserved(map);
    sipp::SafeIntervalSpace space(map);
    sipp::SippSearch search(map, false);
    for (int q = 0; q < 4; ++q) {
      const Cell start = testing::randomCell(rng, map), goal = testing::randomCell(rng, map);
      if (map.blocked(start) || map.blocked(goal)) continue;
      const double r = q % 2 ? kDefaultRadius : rng.uniform(0.2, 0.45);
      space.reset(index, reserved, r, 1.0);
      const double reference = eagerArrival(space, start, goal);
      space.reset(index, reserved, r, 1.0);
      const sipp::SearchResult found = search.run(space, start, goal, Deadline(60.0));
      if (!std::isfinite(reference)) {
        EXPECT_NE(found.status, sipp::SearchResult::Status::kFound) << "trial " << trial;
        ++unreachable;
        continue;
      }
      ASSERT_EQ(found.status, sipp::SearchResult::Status::kFound) << "trial " << trial;
      const double arrival = found.trajectory.points.back().t;
      EXPECT_NEAR(arrival, reference, 1e-9) << "trial " << trial;
      const Cell d{std::abs(goal.x - start.x), std::abs(goal.y - start.y)};
      delayed += arrival > d.x + d.y + 1e-9 ? 1 : 0;
    }
  }
  // The instances must make agents wait or detour, and some must be unsolvable.
  EXPECT_GT(delayed, 100);
  EXPECT_GT(unreachable, 5);
}

}  // namespace
}  // namespace wfsim

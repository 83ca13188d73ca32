#include "wfsim/lower_bounds.hpp"

#include <algorithm>

namespace wfsim {

std::vector<int> bfsDistances(const GridMap& map, Cell source,
                              const std::vector<std::uint8_t>* extraBlocked) {
  std::vector<int> dist(map.cellCount(), -1);
  if (map.blocked(source)) return dist;
  std::vector<int> queue;
  queue.reserve(map.cellCount());
  dist[map.index(source)] = 0;
  queue.push_back(map.index(source));
  static constexpr int kDx[4] = {1, -1, 0, 0};
  static constexpr int kDy[4] = {0, 0, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = map.cellAt(queue[head]);
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (map.blocked(n)) continue;
      const int ni = map.index(n);
      if (dist[ni] >= 0 || (extraBlocked && (*extraBlocked)[ni])) continue;
      dist[ni] = dist[queue[head]] + 1;
      queue.push_back(ni);
    }
  }
  return dist;
}

LowerBounds lowerBounds(const Scenario& scenario) {
  LowerBounds lb;
  for (const Agent& a : scenario.agents) {
    const std::vector<int> dist = bfsDistances(scenario.map, a.goal);
    const int d = dist[scenario.map.index(a.start)];
    const double t = d < 0 ? 0.0 : d / a.speed;
    lb.flowtime += t;
    lb.makespan = std::max(lb.makespan, t);
  }
  return lb;
}

}  // namespace wfsim

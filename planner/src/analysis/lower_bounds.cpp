#include "wfsim/lower_bounds.hpp"

#include <algorithm>
#include <cstdlib>

#include "discrete/grid_graph.hpp"

namespace wfsim {

std::vector<int> bfsDistances(const GridMap& map, Cell source,
                              const std::vector<std::uint8_t>* extraBlocked) {
  std::vector<int> dist, queue;
  if (map.blocked(source)) return std::vector<int>(map.cellCount(), -1);
  discrete::GridGraph(map).breadthFirst(map.index(source), dist, queue, extraBlocked);
  return dist;
}

GridDistance::GridDistance(const GridMap& map)
    : map_(map), g_(map.cellCount(), 0), seen_(map.cellCount(), 0) {}

int GridDistance::operator()(Cell from, Cell to) {
  if (map_.blocked(from) || map_.blocked(to)) return -1;
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    generation_ = 1;
  }
  auto h = [&](Cell c) { return std::abs(c.x - to.x) + std::abs(c.y - to.y); };
  // Bucket k holds the cells queued with f = h(from) + k; f never decreases (consistency).
  const int f0 = h(from);
  for (auto& b : buckets_) b.clear();
  auto push = [&](int cell, int g, int f) {
    const std::size_t k = static_cast<std::size_t>(f - f0);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    g_[cell] = g;
    seen_[cell] = generation_;
    buckets_[k].push_back(cell);
  };
  push(map_.index(from), 0, f0);
  const int target = map_.index(to);
  for (std::size_t k = 0; k < buckets_.size(); ++k) {
    // Each bucket is a stack: the cells pushed last, the deepest, come first, so that on a plateau
    // of equal f the search runs along one shortest path instead of filling the whole rectangle
    // between the two cells (the distance is the same in any order).
    while (!buckets_[k].empty()) {
      const int cell = buckets_[k].back();
      buckets_[k].pop_back();
      const Cell c = map_.cellAt(cell);
      const int g = g_[cell];
      if (g + h(c) != f0 + static_cast<int>(k)) continue;  // queued again with a smaller g
      if (cell == target) return g;
      for (int d = 0; d < 4; ++d) {
        const Cell n = discrete::neighbour(c, d);
        if (map_.blocked(n)) continue;
        const int ni = map_.index(n);
        if (seen_[ni] == generation_ && g_[ni] <= g + 1) continue;
        push(ni, g + 1, g + 1 + h(n));
      }
    }
  }
  return -1;
}

LowerBounds lowerBounds(const Scenario& scenario) {
  LowerBounds lb;
  GridDistance distance(scenario.map);
  for (const Agent& a : scenario.agents) {
    const int d = distance(a.goal, a.start);
    const double t = d < 0 ? 0.0 : d / a.speed;
    lb.flowtime += t;
    lb.makespan = std::max(lb.makespan, t);
  }
  return lb;
}

}  // namespace wfsim

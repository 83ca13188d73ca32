#pragma once

#include <vector>

#include "wfsim/scenario.hpp"

namespace wfsim {

// Breadth-first distances (4-connected, unit steps) from `source` over free cells; -1 where
// unreachable. `extraBlocked` (may be null) marks further cells as blocked, by cell index.
std::vector<int> bfsDistances(const GridMap& map, Cell source,
                              const std::vector<std::uint8_t>* extraBlocked = nullptr);

// 4-connected shortest-path lengths, one query at a time: A* with the Manhattan distance (exact,
// since it is consistent) over integer f buckets, its arrays reused from one query to the next.
// Visits about the cells near the path, where a breadth-first search visits the whole map.
class GridDistance {
 public:
  explicit GridDistance(const GridMap& map);
  // -1 when `to` cannot be reached or either cell is blocked.
  int operator()(Cell from, Cell to);

 private:
  const GridMap& map_;
  std::vector<int> g_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t generation_ = 0;
  std::vector<std::vector<int>> buckets_;
};

struct LowerBounds {
  double flowtime = 0.0;
  double makespan = 0.0;
};

// The paper's normalisation: each agent's 4-connected shortest path length ignoring all other
// agents, divided by its speed; summed and maximised.
LowerBounds lowerBounds(const Scenario& scenario);

}  // namespace wfsim

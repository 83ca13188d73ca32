#pragma once

#include <cstdint>
#include <utility>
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

// Shortest any-angle path lengths, one query at a time: the Euclidean shortest path of a point
// through the free cells (the union of the closed free squares, where two blocked cells touching
// at a corner close the way), which no disc of any radius can beat. The path bends only at convex
// corners of the blocked cells, so this is an A* over their visibility graph. Only lines tangent to
// the blocked cells at their corners can be on a shortest path, so a corner's edges are those
// tangent at both ends; each corner's visible set is found when first needed and kept.
class AnyAngleDistance {
 public:
  explicit AnyAngleDistance(const GridMap& map);
  // -1 when `to` cannot be reached or either cell is blocked.
  double operator()(Cell from, Cell to);

 private:
  struct Corner {
    int x2, y2;  // in half cells: a cell centre (x, y) is (2x, 2y)
    int sx, sy;  // the quadrant of its blocked cell
    bool expanded = false;
    std::vector<std::pair<int, double>> visible;  // corner, distance in cells
  };
  const GridMap& map_;
  std::vector<Corner> corners_;
  std::vector<double> g_;
  std::vector<int> parent_;  // a corner, or -1 for the start
  std::vector<std::uint32_t> seen_;
  std::uint32_t generation_ = 0;
};

// Whether the straight segment between two points given in half cells (a cell centre (x, y) is
// (2x, 2y), a cell corner (2x + 1, 2y + 1)) stays in the closed free region: every cell whose
// interior it crosses is free, where it runs along a grid line a cell on one side is, and it
// passes no grid point between two blocked cells that touch only there (no disc fits through).
bool pointSight(const GridMap& map, int x0, int y0, int x1, int y1);

struct LowerBounds {
  double flowtime = 0.0;
  double makespan = 0.0;
};

// The paper's normalisation: each agent's 4-connected shortest path length ignoring all other
// agents, divided by its speed; summed and maximised.
LowerBounds lowerBounds(const Scenario& scenario);
// The same with each agent's shortest any-angle path (AnyAngleDistance): the bound of the
// any-angle planners' motion model.
LowerBounds anyAngleLowerBounds(const Scenario& scenario);

}  // namespace wfsim

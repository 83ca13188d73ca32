#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "wfsim/grid_map.hpp"

namespace wfsim {

// Reusable single-agent searches on the grid: flat arrays by cell index, no allocation per call
// after the first.
class GridSearch {
 public:
  explicit GridSearch(const GridMap& map);

  // A* on the 4-connected grid with unit costs; the cells from start to goal, empty if none.
  std::vector<Cell> aStar(Cell start, Cell goal, const std::vector<std::uint8_t>* extraBlocked);
  // Theta* any-angle path between cell centres with exact disc line of sight. With
  // occupantRadius >= 0 the extraBlocked cells are not blocked squares but each holds a disc of
  // that radius at its centre (another agent resting at its start or goal): the path may not
  // enter such a cell, and its disc keeps clear of that one (touching allowed).
  std::vector<Cell> thetaStar(Cell start, Cell goal, double radius,
                              const std::vector<std::uint8_t>* extraBlocked,
                              double occupantRadius = -1.0);

 private:
  // One record per cell, so that a visit touches one cache line, not four arrays.
  struct NodeState {
    double g = 0.0;
    int parent = -1;
    std::uint32_t generation = 0;
    bool closed = false;
  };
  struct OpenNode {
    double f;
    double g;
    double offLine;  // distance from the straight start-goal line, times its length
    int cell;
    bool operator<(const OpenNode& o) const;
  };

  const GridMap& map_;
  std::vector<NodeState> node_;
  std::vector<OpenNode> open_;  // a 4-ary heap, kept between calls
  std::uint32_t run_ = 0;
};

double pathLength(const std::vector<Cell>& path);

}  // namespace wfsim

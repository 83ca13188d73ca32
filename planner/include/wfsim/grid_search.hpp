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
  // One 16-byte record per cell, so that a visit touches one cache line, not four arrays.
  struct NodeState {
    double g = 0.0;
    int parent = -1;
    std::uint32_t mark = 0;  // (run << 1) | closed: the record belongs to the search `run`
  };
  // The open lists' entries, ordered by `before`. A*'s keys are integers: f, then the deeper g,
  // then the distance from the straight start-goal line (times its length), then the cell, packed
  // into two words. Theta*'s: f, then the deeper g, then the cell.
  struct CardinalEntry {
    std::uint64_t hi;  // f << 32 | (2^32 - 1 - g)
    std::uint64_t lo;  // offLine << 32 | cell
    static bool before(const CardinalEntry& a, const CardinalEntry& b) {
      return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
    }
  };
  struct AnyAngleEntry {
    double f;
    double g;
    int cell;
    static bool before(const AnyAngleEntry& a, const AnyAngleEntry& b) {
      if (a.f != b.f) return a.f < b.f;
      if (a.g != b.g) return a.g > b.g;
      return a.cell < b.cell;
    }
  };
  template <bool kAnyAngle>
  std::vector<Cell> search(Cell start, Cell goal, double radius,
                           const std::vector<std::uint8_t>* extraBlocked, double occupantRadius);

  const GridMap& map_;
  std::vector<NodeState> node_;
  std::vector<CardinalEntry> cardinalOpen_;  // 4-ary heaps, kept between calls
  std::vector<AnyAngleEntry> anyAngleOpen_;
  std::uint32_t run_ = 0;
};

double pathLength(const std::vector<Cell>& path);

}  // namespace wfsim

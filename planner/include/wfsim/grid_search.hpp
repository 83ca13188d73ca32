#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "wfsim/grid_map.hpp"

namespace wfsim {

// Which rules the egocentric searches follow; the order of the names is that of the repair
// planners' `search` parameter (wfsim, authors).
enum class SearchRule {
  // A*: f = g + h (Manhattan), ties towards the larger g, then the smaller distance from the
  // straight start-goal line, then the cell index. Theta*: Lazy Theta* (Nash et al. 2010), f = g +
  // h (Euclidean), ties towards the larger g, then the cell index; a path may pass a resting disc
  // touching (within the planning tolerance).
  kWfsim,
  // As in the authors' code (PathPlanning/AA-SIPP-m, branch AA-Repair; their paths exactly), both
  // with their open list's order: f, then the larger g, then the higher row (y), then the first
  // queued. A* (sipp.cpp): Manhattan h; successors queued -y, -x, +x, +y. Theta* (aa_sipp.cpp):
  // Euclidean h; successors +y, +x, -x, -y; the line of sight from the parent's parent is checked
  // when a cell is generated, and a cell is queued under the f of the cardinal step, g(expanded
  // cell) + 1 + h, even when it takes the parent's parent and so the shorter g; a queued cell is
  // replaced only by a g smaller by 1e-6 or more; resting discs block as
  // discLineOfSightAmongDiscs(..., authorsTouch).
  kAuthors,
};

// Reusable single-agent searches on the grid: flat arrays by cell index, no allocation per call
// after the first.
class GridSearch {
 public:
  explicit GridSearch(const GridMap& map);

  // A* on the 4-connected grid with unit costs; the cells from start to goal, empty if none.
  std::vector<Cell> aStar(Cell start, Cell goal, const std::vector<std::uint8_t>* extraBlocked,
                          SearchRule rule = SearchRule::kWfsim);
  // Theta* any-angle path between cell centres with exact disc line of sight. With
  // occupantRadius >= 0 the extraBlocked cells are not blocked squares but each holds a disc of
  // that radius at its centre (another agent resting at its start or goal): the path may not
  // enter such a cell, and its disc keeps clear of that one (touching allowed).
  std::vector<Cell> thetaStar(Cell start, Cell goal, double radius,
                              const std::vector<std::uint8_t>* extraBlocked,
                              double occupantRadius = -1.0, SearchRule rule = SearchRule::kWfsim);

 private:
  // One 16-byte record per cell, so that a visit touches one cache line, not four arrays.
  struct NodeState {
    double g = 0.0;
    int parent = -1;
    std::uint32_t mark = 0;  // (run << 1) | closed: the record belongs to the search `run`
  };
  // The record, fresh (g infinite, no parent) unless it belongs to the search marked `touched`.
  static NodeState& touchNode(NodeState& n, std::uint32_t touched) {
    if ((n.mark & ~1u) != touched) {
      n.mark = touched;
      n.g = kInfinity;
      n.parent = -1;
    }
    return n;
  }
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
  // The authors' searches: f, then the larger g, then the higher row, then the first queued.
  struct AuthorsEntry {
    double f;
    double g;
    int cell;
    int row;
    std::uint32_t seq;
    static bool before(const AuthorsEntry& a, const AuthorsEntry& b) {
      if (a.f != b.f) return a.f < b.f;
      if (a.g != b.g) return a.g > b.g;
      if (a.row != b.row) return a.row > b.row;
      return a.seq < b.seq;
    }
  };
  template <bool kAnyAngle>
  std::vector<Cell> authorsSearch(Cell start, Cell goal, double radius,
                                  const std::vector<std::uint8_t>* extraBlocked,
                                  double occupantRadius);
  std::uint32_t nextRun();
  std::vector<Cell> pathTo(int t) const;
  template <bool kAnyAngle>
  std::vector<Cell> search(Cell start, Cell goal, double radius,
                           const std::vector<std::uint8_t>* extraBlocked, double occupantRadius);

  const GridMap& map_;
  std::vector<NodeState> node_;
  std::vector<CardinalEntry> cardinalOpen_;  // 4-ary heaps, kept between calls
  std::vector<AnyAngleEntry> anyAngleOpen_;
  std::vector<AuthorsEntry> authorsOpen_;
  std::uint32_t run_ = 0;
};

double pathLength(const std::vector<Cell>& path);

}  // namespace wfsim

#pragma once

// Geometry and interval queries of the prioritized SIPP planners, with reusable buffers: the
// searches cannot afford an allocation per query in their inner loop.

#include <cstdint>
#include <optional>
#include <vector>

#include "wfsim/collision.hpp"
#include "wfsim/grid_map.hpp"
#include "wfsim/motion_index.hpp"

namespace wfsim::sipp {

// Resting discs at cell centres: the start cells of the agents not yet planned (revised
// prioritized planning). Static while one agent is planned.
class ReservedDiscs {
 public:
  explicit ReservedDiscs(const GridMap& map);
  void reserve(Cell c, double radius);
  void release(Cell c);
  // True when a disc of radius r swept along a-b overlaps a reserved disc deeper than the
  // planning tolerance.
  bool overlaps(const Vec2& a, const Vec2& b, double r) const;
  double maxRadius() const { return maxRadius_; }

 private:
  CellBox cells_;  // the map's
  int width_;
  double maxRadius_ = 0.0;
  std::vector<double> radius_;  // by cell index; 0 when the cell is not reserved
};

// Interval queries against a MotionIndex, equal to the core's functions of the same names, with
// one buffer for all calls.
class IntervalQueries {
 public:
  // Appends the safe intervals within [from, inf) of a disc of radius r resting at p.
  void appendSafeIntervals(const MotionIndex& index, const Vec2& p, double r, double from,
                           std::vector<Interval>& out);
  std::optional<double> earliestDeparture(const MotionIndex& index, const Vec2& a, const Vec2& b,
                                          double duration, double r, double earliest,
                                          double latest);

 private:
  std::vector<Interval> scratch_;
};

// The trajectory with every move longer than one unit cut into unit-length pieces: the index
// files a piece under every cell of its bounding box, so long diagonal pieces would crowd it.
Trajectory densified(const Trajectory& trajectory);

}  // namespace wfsim::sipp

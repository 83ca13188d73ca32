#include "sipp_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace wfsim::sipp {

ReservedDiscs::ReservedDiscs(const GridMap& map)
    : cells_{0, 0, map.width() - 1, map.height() - 1},
      width_(map.width()),
      radius_(map.cellCount(), 0.0) {}

void ReservedDiscs::reserve(Cell c, double radius) {
  radius_[c.y * width_ + c.x] = radius;
  maxRadius_ = std::max(maxRadius_, radius);
}

void ReservedDiscs::release(Cell c) {
  radius_[c.y * width_ + c.x] = 0.0;
}

bool ReservedDiscs::overlaps(const Vec2& a, const Vec2& b, double r) const {
  // A centre within r + maxRadius of the segment lies in a cell whose square, grown by
  // r + maxRadius - 0.5, the segment meets.
  return forEachCellAlong(a, b, std::max(0.0, r + maxRadius_ - 0.5), cells_, [&](Cell c) {
    const double rc = radius_[c.y * width_ + c.x];
    if (rc <= 0.0) return false;
    const double reachHere = r + rc - kPlanningTolerance;
    return pointSegmentDistance2(centerOf(c), a, b) < reachHere * reachHere;
  });
}

void IntervalQueries::appendSafeIntervals(const MotionIndex& index, const Vec2& p, double r,
                                          double from, std::vector<Interval>& out) {
  wfsim::appendSafeIntervals(index, p, r, from, out, &scratch_);
}

std::optional<double> IntervalQueries::earliestDeparture(const MotionIndex& index, const Vec2& a,
                                                         const Vec2& b, double duration, double r,
                                                         double earliest, double latest) {
  return wfsim::earliestDeparture(index, a, b, duration, r, earliest, latest, &scratch_);
}

Trajectory densified(const Trajectory& trajectory) {
  Trajectory out;
  const auto& pts = trajectory.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) {
      const Waypoint& a = pts[i - 1];
      const Waypoint& b = pts[i];
      const int pieces = static_cast<int>(std::ceil((b.p - a.p).norm() - 1e-9));
      for (int k = 1; k < pieces; ++k) {
        const double s = static_cast<double>(k) / pieces;
        out.points.push_back({a.t + (b.t - a.t) * s, a.p + (b.p - a.p) * s});
      }
    }
    out.points.push_back(pts[i]);
  }
  return out;
}

}  // namespace wfsim::sipp

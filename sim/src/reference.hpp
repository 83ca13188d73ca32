#pragma once

// The position a robot should have, sampled at increasing times without searching the
// trajectory again each step.

#include "wfsim/trajectory.hpp"

namespace wfsim::sim {

class ReferenceCursor {
 public:
  explicit ReferenceCursor(const Trajectory& trajectory) : points_(&trajectory.points) {}

  // t must not decrease from one call to the next.
  Vec2 at(double t) {
    const auto& pts = *points_;
    while (next_ < pts.size() && pts[next_].t <= t) ++next_;
    if (next_ == 0) return pts.front().p;
    if (next_ == pts.size()) return pts.back().p;
    const Waypoint& a = pts[next_ - 1];
    const Waypoint& b = pts[next_];
    return a.p + (b.p - a.p) * ((t - a.t) / (b.t - a.t));
  }

 private:
  const std::vector<Waypoint>* points_;
  std::size_t next_ = 0;  // first waypoint later than the last query
};

}  // namespace wfsim::sim

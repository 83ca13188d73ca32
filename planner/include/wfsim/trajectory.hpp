#pragma once

#include <string>
#include <vector>

#include "wfsim/geometry.hpp"

namespace wfsim {

struct Waypoint {
  double t = 0.0;
  Vec2 p = Vec2::Zero();
};

// Timed waypoints with straight constant-speed motion between consecutive ones. Two equal
// consecutive positions are a wait; the agent rests at its last waypoint forever after.
struct Trajectory {
  std::vector<Waypoint> points;

  bool empty() const { return points.empty(); }
  double endTime() const { return points.empty() ? 0.0 : points.back().t; }
  Vec2 positionAt(double t) const;
  // The time the agent reaches its final position for the last time (trailing waits excluded).
  double arrivalTime() const;
  // Drops waypoints that lie on the straight timed line between their neighbours.
  void simplify();
};

// One constant-velocity piece: position p0 + v * (t - t0) for t in [t0, t1].
struct Motion {
  double t0 = 0.0;
  double t1 = 0.0;
  Vec2 p0 = Vec2::Zero();
  Vec2 v = Vec2::Zero();

  Vec2 at(double t) const { return p0 + v * (t - t0); }
};

// The pieces of a trajectory, followed by its rest at the last waypoint until `horizon` (which
// may be infinite).
std::vector<Motion> motionsOf(const Trajectory& trajectory, double horizon);

}  // namespace wfsim

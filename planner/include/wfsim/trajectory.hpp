#pragma once

#include <string>
#include <vector>

#include "wfsim/geometry.hpp"

namespace wfsim {

// The times the model keeps to its 1e-6 resolution: doubles up to 1e9 lie 1.2e-7 apart at most,
// so a time, and a difference of two, stays exact to 1e-6 through the sums the model takes. (At
// 1e16 they are 2 apart and a short move vanishes.) Scenarios and plans with a time beyond it are
// refused when read, and no plan beyond it is written.
inline constexpr double kMaxTime = 1e9;
// "WHAT = T is beyond the model's time range (at most 1e9)", the one message of a refused time.
std::string beyondTimeRange(const std::string& what, double t);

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

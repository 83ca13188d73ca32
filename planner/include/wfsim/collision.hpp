#pragma once

#include <optional>
#include <vector>

#include "wfsim/geometry.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

// A time interval; empty when lo >= hi.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool empty() const { return !(lo < hi); }
};

// Closed-form moving-disc test (Guy & Karamouzas): the relative position of two discs is
// d(t) = d0 + dv * t. Returns the earliest t in [lo, hi] at which |d(t)| < reach - tolerance, that
// is the discs overlap by more than kContactTolerance; reach is the sum of the radii.
std::optional<double> firstOverlap(const Vec2& d0, const Vec2& dv, double lo, double hi,
                                   double reach, double tolerance = kContactTolerance);
// The smallest |d(t)| over t in [lo, hi] and the time at which it occurs.
struct Closest {
  double distance = 0.0;
  double t = 0.0;
};
Closest closestApproach(const Vec2& d0, const Vec2& dv, double lo, double hi);

// Two constant-velocity discs over the intersection of their time windows.
std::optional<double> firstOverlap(const Motion& a, double ra, const Motion& b, double rb,
                                   double tolerance = kContactTolerance);

struct Contact {
  double t = 0.0;      // first instant of overlap deeper than the tolerance
  double depth = 0.0;  // the deepest overlap of the first overlapping episode's piece
  double deepestT = 0.0;
  Vec2 pa = Vec2::Zero();  // positions at deepestT
  Vec2 pb = Vec2::Zero();
};

// The first contact of two trajectories, each resting at its last waypoint forever after.
std::optional<Contact> firstContact(const Trajectory& a, double ra, const Trajectory& b, double rb);

// The set of departure times t0 at which a disc of radius r moving from `from` to `to` during
// [t0, t0 + duration] overlaps (deeper than the tolerance) the disc of radius rOther following
// `other`. The set is convex, so it is one interval; empty when there is none. Exact: the extreme
// departures are found among the vertices, edges and tangent points of the region in the
// (time since departure, departure) plane. duration = 0 gives the times a disc resting at `from`
// is hit.
Interval forbiddenDepartures(const Vec2& from, const Vec2& to, double duration, double r,
                             const Motion& other, double rOther,
                             double tolerance = kPlanningTolerance);

}  // namespace wfsim

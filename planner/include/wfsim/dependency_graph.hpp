#pragma once

// The order in which a plan's robots pass each place, derived from their continuous swept discs:
// the dependency graph of ordered execution. After the action dependency graph of Hoenig et al.
// (RA-L 2019), but in continuous space: a dependency pairs one straight segment of a leader's path
// with one of a follower's whose discs come within reach, and the follower's limit is a critical
// point computed from the leader's current progress (Pecora et al., ICAPS 2018), so a robot driving
// behind another keeps driving behind it.

#include <optional>
#include <ranges>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

// Dependencies are derived with this overlap depth in hand: a plan passing at touching distance
// (which the model allows, and planners keep kPlanningTolerance in hand) lies outside every
// dependency it gives, and a follower held at a critical point overlaps its leader by less than
// kContactTolerance.
inline constexpr double kOrderTolerance = 0.75 * kContactTolerance;
// Two stretches depend on each other only where their discs can overlap deeper than the
// validator allows. Shallower, no timing of the two makes a conflict; and a valid plan may pass
// such a pair with both robots at its closest places at once, so ordering it (within
// kOrderTolerance) would give dependencies both ways, a deadlock.
inline constexpr double kDependencyTolerance = kContactTolerance;

// A robot's path with the plan's waits removed: one straight segment per planned move; progress is
// the arc length along it. Consecutive segments in one direction form a stretch, the unit of the
// dependency graph (a cardinal plan's unit moves along an aisle are one stretch).
class ProgressPath {
 public:
  ProgressPath() = default;
  explicit ProgressPath(const Trajectory& trajectory);

  int segments() const { return static_cast<int>(speed_.size()); }
  double length() const { return at_.back(); }
  // Progress at vertex m (m = 0 .. segments()).
  double start(int m) const { return at_[m]; }
  const Vec2& vertex(int m) const { return vertices_[m]; }
  // The planned speed on segment m.
  double speed(int m) const { return speed_[m]; }
  // The segment s lies on: at a vertex the one leaving it; the last one at the end.
  int segmentAt(double s) const {
    std::size_t hint = 0;
    return segmentAt(s, hint);
  }
  // Exact at the vertices.
  Vec2 position(double s) const {
    std::size_t hint = 0;
    return position(s, hint);
  }
  // The same with a cursor: hint is the answer to an earlier query, so a caller whose progress
  // only grows finds the segment in amortised O(1); any hint gives the same answer.
  int segmentAt(double s, std::size_t& hint) const;
  Vec2 position(double s, std::size_t& hint) const;

  int stretches() const { return static_cast<int>(firstOfStretch_.size()) - 1; }
  int stretchOf(int segment) const { return stretchOfSegment_[segment]; }
  // The vertex at which stretch k begins (k = 0 .. stretches(), the last one the goal).
  int stretchVertex(int k) const { return firstOfStretch_[k]; }

 private:
  std::vector<Vec2> vertices_;
  std::vector<double> at_{0.0};
  std::vector<double> speed_;
  std::vector<int> firstOfStretch_{0};
  std::vector<int> stretchOfSegment_;
};

// The plan's progress over time: knots (t, s) at the trajectory's waypoints, both non-decreasing,
// linear between them; the knots' progress values are exactly the path's vertex values.
class PlannedProgress {
 public:
  PlannedProgress() = default;
  PlannedProgress(const Trajectory& trajectory, const ProgressPath& path);

  // Each lookup by time (at, nextKnotAfter, timeAt) may be given a cursor, the one by progress
  // (depart) another: an earlier answer, so that a caller whose time or progress only grows
  // finds its piece in amortised O(1). Any cursor gives the same answer as none.
  double at(double t) const {
    std::size_t hint = 0;
    return at(t, hint);
  }
  double at(double t, std::size_t& timeHint) const;
  // The first and the last time the plan is at progress s (kInfinity after the goal is reached).
  double arrive(double s) const;
  double depart(double s) const {
    std::size_t hint = 0;
    return depart(s, hint);
  }
  double depart(double s, std::size_t& progressHint) const;
  // The first knot time strictly after t, or kInfinity.
  double nextKnotAfter(double t) const {
    std::size_t hint = 0;
    return nextKnotAfter(t, hint);
  }
  double nextKnotAfter(double t, std::size_t& timeHint) const;
  // The time progress reaches s on the piece that holds t (s between the piece's ends).
  double timeAt(double s, double t) const {
    std::size_t hint = 0;
    return timeAt(s, t, hint);
  }
  double timeAt(double s, double t, std::size_t& timeHint) const;
  // One linear piece of the plan, from knot (t0, s0) to knot (t1, s1); after the last knot
  // t1 = kInfinity and s1 = s0. at() computes exactly what PlannedProgress::at does inside it.
  struct Piece {
    double t0 = 0.0, t1 = -kInfinity, s0 = 0.0, s1 = 0.0;
    double at(double t) const { return s0 == s1 ? s0 : s0 + (s1 - s0) * ((t - t0) / (t1 - t0)); }
  };
  // The piece holding [t0, t1] strictly inside it (its first knot before t0, its next after t1),
  // or nullopt when a knot lies within [t0, t1] or t0 is at or before the first knot.
  std::optional<Piece> pieceHolding(double t0, double t1, std::size_t& timeHint) const;
  // The same knots with every time multiplied by factor.
  PlannedProgress scaled(double factor) const;
  double arrival() const;  // when the plan reaches the end of the path for the last time

 private:
  std::vector<double> t_;
  std::vector<double> s_;
};

struct Dependency {
  int leader = -1;  // passes first in the plan
  int follower = -1;
  int leaderStretch = -1;
  int followerStretch = -1;
};

class DependencyGraph {
 public:
  // The schedule must be in scenario order. Pairs of stretches are found with a grid of the
  // map's cells (each pair met once), not by testing every pair.
  DependencyGraph(const Scenario& scenario, const Plan& plan);

  int robots() const { return static_cast<int>(paths_.size()); }
  const ProgressPath& path(int robot) const { return paths_[robot]; }
  const PlannedProgress& planned(int robot) const { return planned_[robot]; }
  const std::vector<Dependency>& dependencies() const { return deps_; }
  // Indices into dependencies() of those whose follower is `robot` on its stretch k (the
  // dependencies are sorted by follower stretch).
  auto following(int robot, int k) const {
    const int g = stretchBase_[robot] + k;
    return std::views::iota(offsets_[g], offsets_[g + 1]);
  }
  // Segment pairs whose order the plan's timing does not decide (both robots at the closest
  // places at once, overlapping by less than kContactTolerance); ordered by first arrival.
  int undecided() const { return undecided_; }
  double buildSeconds() const { return buildSeconds_; }

  // The furthest progress the follower of dependency d may reach while the leader is at
  // leaderProgress: just before the first place on the follower's segment where its disc would
  // reach into the leader's remaining positions on the leader's segment. kInfinity when none.
  // `margin` widens the reach (bodies off their references).
  double criticalPoint(const Dependency& d, double leaderProgress, double margin = 0.0) const;
  // Where the plan has the follower of d the last time it has the leader at leaderProgress. A
  // hold never needs to keep the follower behind it: the plan (valid) passes the pair's region
  // of overlap on the leader's side, so from there on the leader's remaining positions are
  // within kContactTolerance at most. (The critical point lies beyond it unless the plan itself
  // passes within kOrderTolerance.)
  double plannedFollower(const Dependency& d, double leaderProgress) const {
    return planned_[d.follower].at(planned_[d.leader].depart(leaderProgress));
  }

 private:
  std::vector<ProgressPath> paths_;
  std::vector<PlannedProgress> planned_;
  std::vector<double> reach_;  // radius per robot
  std::vector<Dependency> deps_;
  // Dependencies by follower stretch: those of global stretch g are deps_[offsets_[g] ..
  // offsets_[g + 1]), robot i's stretches starting at g = stretchBase_[i].
  std::vector<int> stretchBase_;
  std::vector<int> offsets_;
  int undecided_ = 0;
  double buildSeconds_ = 0.0;
};

// The smallest w in [0, length] at which a disc centre at from + dir * w (dir a unit vector) comes
// closer than reach to the segment [c0, c1]; nullopt when it never does.
std::optional<double> firstEntry(const Vec2& from, const Vec2& dir, double length, const Vec2& c0,
                                 const Vec2& c1, double reach);

}  // namespace wfsim

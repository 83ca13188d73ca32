#pragma once

#include <cstdint>
#include <vector>

#include "wfsim/collision.hpp"
#include "wfsim/grid_map.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

// A spatial index of fixed trajectories: each motion piece (and the final rest, forever) is filed
// under every map cell its swept disc touches, so a query visits only the pieces nearby.
class MotionIndex {
 public:
  struct Entry {
    Motion motion;
    double radius = 0.0;
    int agent = -1;
  };

  MotionIndex(int width, int height);

  void add(int agent, const Trajectory& trajectory, double radius);

  // The merged times at which a disc of radius r resting at the centre of `cell` overlaps an
  // indexed trajectory, kept up to date as trajectories are added. Valid for one radius below 0.5
  // (the first one asked for); nullptr for any other, and the caller computes them afresh.
  const std::vector<Interval>* unsafeAtCentre(Cell cell, double r) const;
  double maxRadius() const { return maxRadius_; }
  const std::vector<Entry>& entries() const { return entries_; }

  // Calls f(const Entry&) once for every piece whose swept disc may reach the box [lo, hi] during
  // [t0, t1]. The box is the caller's swept disc, its radius included.
  template <class F>
  void forEachNear(const Vec2& lo, const Vec2& hi, double t0, double t1, F&& f) const {
    const int x0 = clampX(lo.x()), x1 = clampX(hi.x());
    const int y0 = clampY(lo.y()), y1 = clampY(hi.y());
    ++stamp_;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        for (const Filed& p : buckets_[y * width_ + x]) {
          // The piece's times are kept beside its id so that the time test reads no entry.
          if (p.t1 < t0 || p.t0 > t1 || seen_[p.id] == stamp_) continue;
          seen_[p.id] = stamp_;
          f(entries_[p.id]);
        }
      }
    }
  }

 private:
  int clampX(double x) const;
  int clampY(double y) const;

  struct Filed {
    double t0;
    double t1;
    int id;
  };

  int width_;
  int height_;
  double maxRadius_ = 0.0;
  std::vector<Entry> entries_;
  std::vector<std::vector<Filed>> buckets_;  // by cell
  // Query de-duplication scratch; the index belongs to one planning run, never shared by threads.
  mutable std::vector<std::uint32_t> seen_;
  mutable std::uint32_t stamp_ = 0;
  // Cache of unsafeAtCentre(): per cell, how many bucket entries are folded in and the result.
  mutable double cachedRadius_ = -1.0;
  mutable std::vector<std::uint32_t> folded_;
  mutable std::vector<std::vector<Interval>> unsafe_;
};

// The maximal time intervals within [from, inf) in which a disc of radius r resting at p overlaps
// none of the indexed trajectories.
std::vector<Interval> safeIntervals(const MotionIndex& index, const Vec2& p, double r,
                                    double from = 0.0);

// The earliest departure t0 in [earliest, latest] at which moving from a to b in `duration` is
// collision-free against the index; nullopt when there is none. The rest before and after the
// move is not checked (safe intervals do that).
std::optional<double> earliestDeparture(const MotionIndex& index, const Vec2& a, const Vec2& b,
                                        double duration, double r, double earliest, double latest);

// True when the move departing at t0 collides with an indexed trajectory.
bool moveCollides(const MotionIndex& index, const Vec2& a, const Vec2& b, double t0,
                  double duration, double r);

}  // namespace wfsim

#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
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
  // Room for `pieces` pieces in all, so that adding them copies no entries (a bound on the count
  // costs only address space: pages are touched when filled).
  void reserve(std::size_t pieces);
  // Removes every piece of `agent` (lifelong planning replaces a robot's trajectory when it takes
  // its next task, so the past leaves the index); later add() calls reuse their slots.
  void removeAgent(int agent);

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

  // Calls f(const Entry&) once for every piece that may reach a disc of radius r moving from a
  // to b in `duration`, departing at some time in [t0, t1]: each cell near the segment is read
  // once, over the times the disc can be near it, so long moves cost their length, not the area
  // of their bounding box. An f that returns bool stops the walk by returning true.
  template <class F>
  void forEachAlong(const Vec2& a, const Vec2& b, double r, double duration, double t0, double t1,
                    F&& f) const {
    ++stamp_;
    forEachCellAlong(a, b, r, CellBox{0, 0, width_ - 1, height_ - 1},
                     [&](Cell c, double lo, double hi) {
                       const double from = t0 + lo * duration, until = t1 + hi * duration;
                       for (const Filed& p : buckets_[c.y * width_ + c.x]) {
                         if (p.t1 < from || p.t0 > until || seen_[p.id] == stamp_) continue;
                         seen_[p.id] = stamp_;
                         if (detail::callStops(f, entries_[p.id]))
                           return true;  // the caller has its answer
                       }
                       return false;
                     });
  }

 private:
  int clampX(double x) const;
  int clampY(double y) const;

  struct Filed {
    double t0;
    double t1;
    int id;
  };

  // The cells whose buckets file a piece (those its swept disc's box touches).
  template <class F>
  void forEachCellOf(const Motion& m, double radius, F&& f) const {
    const Vec2 end = std::isfinite(m.t1) ? m.at(m.t1) : m.p0;
    const Vec2 lo = m.p0.cwiseMin(end).array() - radius;
    const Vec2 hi = m.p0.cwiseMax(end).array() + radius;
    for (int y = clampY(lo.y()); y <= clampY(hi.y()); ++y) {
      for (int x = clampX(lo.x()); x <= clampX(hi.x()); ++x) f(y * width_ + x);
    }
  }

  int width_;
  int height_;
  double maxRadius_ = 0.0;
  std::vector<std::vector<int>> byAgent_;  // entry ids by agent, for removeAgent()
  std::vector<int> freeIds_;               // slots of removed entries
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
// The same, appended to `out`; `scratch`, when given, is reused instead of allocating.
void appendSafeIntervals(const MotionIndex& index, const Vec2& p, double r, double from,
                         std::vector<Interval>& out, std::vector<Interval>* scratch = nullptr);

// The earliest departure t0 in [earliest, latest] at which moving from a to b in `duration` is
// collision-free against the index; nullopt when there is none. The rest before and after the
// move is not checked (safe intervals do that). `scratch`, when given, is reused for the
// forbidden intervals instead of allocating.
std::optional<double> earliestDeparture(const MotionIndex& index, const Vec2& a, const Vec2& b,
                                        double duration, double r, double earliest, double latest,
                                        std::vector<Interval>* scratch = nullptr);

// True when the move departing at t0 collides with an indexed trajectory.
bool moveCollides(const MotionIndex& index, const Vec2& a, const Vec2& b, double t0,
                  double duration, double r);

}  // namespace wfsim

#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <unordered_map>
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
    forEachFilingAlong(a, b, r, duration, t0, t1, [&](const Filing& p) {
      if (seen_[p.id] == stamp_) return false;
      seen_[p.id] = stamp_;
      return detail::callStops(f, entries_[p.id]);  // true: the caller has its answer
    });
  }

  // A piece as filed in the bucket of one cell near a move, with the part [lo, hi] of the move
  // (fractions of it) within that cell's reach.
  struct Filing {
    double t0;
    double t1;
    double lo;
    double hi;
    int id;
  };
  // Calls g(const Filing&) for every filing that forEachAlong(a, b, r, duration, t0, t1, f) reads
  // and keeps by its times, a piece once per such cell (a query of the same move for departures
  // within [t0, t1] keeps a subset of them: MoveQueries). A g that returns true stops the walk.
  template <class G>
  void forEachFilingAlong(const Vec2& a, const Vec2& b, double r, double duration, double t0,
                          double t1, G&& g) const {
    forEachCellAlong(a, b, r, CellBox{0, 0, width_ - 1, height_ - 1},
                     [&](Cell c, double lo, double hi) {
                       const double from = t0 + lo * duration, until = t1 + hi * duration;
                       for (const Filed& p : buckets_[c.y * width_ + c.x]) {
                         if (p.t1 < from || p.t0 > until) continue;
                         if (g(Filing{p.t0, p.t1, lo, hi, p.id})) return true;
                       }
                       return false;
                     });
  }

  // Bumped whenever pieces leave the index, so that what was computed about a piece id can be
  // known to be stale (removeAgent reuses the ids).
  std::uint64_t removals() const { return removals_; }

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
  std::uint64_t removals_ = 0;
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

// moveCollides() and earliestDeparture() asked many times about one move, with the same answers:
// the pieces near the move are gathered from the buckets once for a window of departures, and
// each piece's forbidden departures are computed once for each move it is asked about (kept
// across setMove() calls while no piece leaves the index). The index must not change between
// setMove() and the last query about that move.
class MoveQueries {
 public:
  explicit MoveQueries(const MotionIndex& index) : index_(index) {}

  // The move from a to b in `duration` of a disc of radius r, for the queries that follow.
  void setMove(const Vec2& a, const Vec2& b, double duration, double r);
  // moveCollides(index, a, b, t0, duration, r).
  bool collides(double t0);
  // earliestDeparture(index, a, b, duration, r, earliest, latest).
  std::optional<double> earliestDeparture(double earliest, double latest);

 private:
  // Gathers the filings for departures in [lo, hi] (and some more), calling test(filing) for
  // each until it returns true; returns whether it did.
  template <class Test>
  bool gather(double lo, double hi, Test&& test);
  // The filings kept for departures in [t0, t1], each piece once: calls f(id) until it says stop.
  template <class F>
  bool forEachKept(double t0, double t1, F&& f);
  Interval forbidden(int id);
  std::size_t slotOf(std::uint64_t key) const;  // in cache_

  struct MoveKey {
    double ax, ay, bx, by, duration, r;
    bool operator==(const MoveKey&) const = default;
  };
  struct Cached {
    std::uint64_t key = 0;  // piece id and move number, + 1; 0 for an empty slot
    Interval iv;
  };

  const MotionIndex& index_;
  Vec2 a_ = Vec2::Zero(), b_ = Vec2::Zero();
  double duration_ = 0.0, r_ = 0.0;
  static constexpr std::uint32_t kNoMove = 0xFFFFFFFF;
  std::uint32_t move_ = kNoMove;  // the move's number in moves_
  std::vector<MotionIndex::Filing> filings_;
  double coveredLo_ = 1.0, coveredHi_ = 0.0;  // the departures filings_ is complete for
  std::vector<std::uint32_t> seen_;           // by piece id: the query that last met it
  std::uint32_t stamp_ = 0;
  std::vector<Interval> forbidden_;
  struct MoveHash {
    std::size_t operator()(const MoveKey& k) const;
  };
  // Forbidden departures by piece and move: an open-addressing table, and the moves numbered.
  std::unordered_map<MoveKey, std::uint32_t, MoveHash> moves_;
  std::vector<Cached> cache_;
  std::size_t cached_ = 0;
  std::uint64_t removals_ = 0;
};

}  // namespace wfsim

#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "wfsim/geometry.hpp"
#include "wfsim/grid_map.hpp"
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

// The contact of two pieces whose first overlap (firstOverlap) is at t.
Contact contactOf(const Motion& a, double ra, const Motion& b, double rb, double t);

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

// A rectangle of cells, bounds included.
struct CellBox {
  int x0 = INT_MIN / 2;
  int y0 = INT_MIN / 2;
  int x1 = INT_MAX / 2;
  int y1 = INT_MAX / 2;
};

namespace detail {
// Calls f; true when it returns bool and says stop.
template <class F, class... A>
bool callStops(F& f, A&&... args) {
  if constexpr (std::is_same_v<std::invoke_result_t<F&, A&&...>, bool>) {
    return f(std::forward<A>(args)...);
  } else {
    f(std::forward<A>(args)...);
    return false;
  }
}
}  // namespace detail

// The one walk of the cells near a segment, which line of sight, the walls' check and the motion
// index share: calls f for every cell of `box` whose square, grown by r on each side, holds a
// point of the segment a-b. It visits O(length) cells, not the segment's bounding box. An
// f(Cell, double lo, double hi) is called column by column, each column by rising y, and is told
// the part [lo, hi] of the segment (as fractions of it) within that grown square. An f(Cell) is
// called for those cells and a few more near them, in no promised order (cheaper, when the
// caller's own test decides anyway). An f that returns bool stops the walk by returning true, and
// the walk then returns true.
template <class F>
bool forEachCellAlong(const Vec2& a, const Vec2& b, double r, const CellBox& box, F&& f) {
  constexpr bool kWithParts = std::is_invocable_v<F, Cell, double, double>;
  const Vec2 d = b - a;
  const double reach = 0.5 + r;
  // floor(v + 0.5) without a library call (std::floor is one on the baseline x86-64).
  auto cellOf = [](double v) {
    const double u = v + 0.5;
    const int i = static_cast<int>(u);
    return u < i ? i - 1 : i;
  };
  if constexpr (!kWithParts) {
    // The order is the caller's no concern: lines across the axis of lesser extent, so that
    // there are fewer of them, and no division per line.
    const int o = std::abs(d.x()) <= std::abs(d.y()) ? 0 : 1, in = 1 - o;
    const int oLo = o == 0 ? box.x0 : box.y0, oHi = o == 0 ? box.x1 : box.y1;
    const int iLo = o == 0 ? box.y0 : box.x0, iHi = o == 0 ? box.y1 : box.x1;
    const bool flat = std::abs(d[o]) < 1e-12;
    const double inv = flat ? 0.0 : 1.0 / d[o];
    const int c0 = std::max(oLo, cellOf(std::min(a[o], b[o]) - r));
    const int c1 = std::min(oHi, cellOf(std::max(a[o], b[o]) + r));
    for (int c = c0; c <= c1; ++c) {
      double s0 = 0.0, s1 = 1.0;
      if (!flat) {
        double u = (c - reach - a[o]) * inv, v = (c + reach - a[o]) * inv;
        if (u > v) std::swap(u, v);
        s0 = std::max(0.0, u);
        s1 = std::min(1.0, v);
        if (s0 > s1) continue;
      }
      const double p = a[in] + s0 * d[in], q = a[in] + s1 * d[in];
      const int e0 = std::max(iLo, cellOf(std::min(p, q) - r));
      const int e1 = std::min(iHi, cellOf(std::max(p, q) + r));
      for (int e = e0; e <= e1; ++e) {
        if (detail::callStops(f, o == 0 ? Cell{c, e} : Cell{e, c})) return true;
      }
    }
    return false;
  } else {
    // The fractions of the segment whose coordinate `axis` lies within reach of c.
    auto near = [&](int axis, int c, double& lo, double& hi) {
      if (std::abs(d[axis]) < 1e-12) {
        lo = 0.0;
        hi = std::abs(a[axis] - c) <= reach ? 1.0 : -1.0;
        return;
      }
      double u = (c - reach - a[axis]) / d[axis], v = (c + reach - a[axis]) / d[axis];
      if (u > v) std::swap(u, v);
      lo = std::max(0.0, u);
      hi = std::min(1.0, v);
    };
    const int x0 = std::max(box.x0, cellOf(std::min(a.x(), b.x()) - r));
    const int x1 = std::min(box.x1, cellOf(std::max(a.x(), b.x()) + r));
    for (int x = x0; x <= x1; ++x) {
      double xlo, xhi;
      near(0, x, xlo, xhi);
      if (xlo > xhi) continue;
      const double ya = a.y() + xlo * d.y(), yb = a.y() + xhi * d.y();
      const int y0 = std::max(box.y0, cellOf(std::min(ya, yb) - r));
      const int y1 = std::min(box.y1, cellOf(std::max(ya, yb) + r));
      for (int y = y0; y <= y1; ++y) {
        double ylo, yhi;
        near(1, y, ylo, yhi);
        const double lo = std::max(xlo, ylo), hi = std::min(xhi, yhi);
        if (lo <= hi && detail::callStops(f, Cell{x, y}, lo, hi)) return true;
      }
    }
    return false;
  }
}

// Distance from the segment a-b to the unit square of cell c.
double segmentCellDistance(const Vec2& a, const Vec2& b, Cell c);

// The deepest a disc of radius r swept along the segment a-b reaches into a blocked cell (cells
// outside the map count as blocked); depth <= 0 when it keeps clear. `extraBlocked` (may be null)
// blocks more cells, by index.
struct WallPenetration {
  double depth = -kInfinity;
  Cell cell;
};
WallPenetration wallPenetration(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                                const std::vector<std::uint8_t>* extraBlocked);

// True when that disc overlaps no blocked cell deeper than the planning tolerance.
bool discLineOfSight(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                     const std::vector<std::uint8_t>* extraBlocked);

// The same for walls; the cells marked in `occupied` instead each hold a disc of radius
// occupantRadius at their centre, which the swept disc may touch but not overlap (within the
// planning tolerance). With `authorsTouch` a disc blocks as in the authors' AA-Repair: when its
// centre's distance from the segment (|cross| / length where it projects inside), in floating
// point, is below r + occupantRadius widened by one unit in the last place (their radius
// sqrt(2.0) / 4.0 is one above kDefaultRadius). Exactly touching segments are then blocked or
// not by the rounding of that quotient, as in theirs.
bool discLineOfSightAmongDiscs(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                               const std::vector<std::uint8_t>& occupied, double occupantRadius,
                               bool authorsTouch = false);

}  // namespace wfsim

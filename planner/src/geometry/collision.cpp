#include "wfsim/collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace wfsim {

namespace {

// Roots of |d0 + dd * s|^2 = R^2, sorted; none when the line misses the circle or dd is ~zero.
int circleRoots(const Vec2& d0, const Vec2& dd, double R, double roots[2],
                double minSquaredSpeed = 1e-24) {
  const double a = dd.squaredNorm();
  if (a < minSquaredSpeed || a == 0.0) return 0;  // the caller decides what a crawl means
  const double b = d0.dot(dd);
  const double c = d0.squaredNorm() - R * R;
  const double disc = b * b - a * c;
  if (disc < 0.0) return 0;
  const double sq = std::sqrt(disc);
  // Numerically stable pair of roots.
  const double q = b >= 0.0 ? -(b + sq) : -(b - sq);
  double r0 = q / a;
  double r1 = q != 0.0 ? c / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  roots[0] = r0;
  roots[1] = r1;
  return 2;
}

}  // namespace

std::optional<double> firstOverlap(const Vec2& d0, const Vec2& dv, double lo, double hi,
                                   double reach, double tolerance) {
  const double R = reach - tolerance;
  if (R <= 0.0 || lo > hi) return std::nullopt;
  const Vec2 start = d0 + dv * lo;
  if (start.squaredNorm() < R * R) return lo;
  double roots[2];
  // Solve in time since lo, which keeps precision when lo is large.
  if (circleRoots(start, dv, R, roots) == 0) {
    // A crawl over a long window still closes the distance: solve along the unit direction, so
    // that a relative speed whose square underflows is not taken for none.
    const double speed = std::hypot(dv.x(), dv.y());  // not norm(): its square may underflow
    if (!(speed > 0.0) || dv.squaredNorm() >= 1e-24) return std::nullopt;
    if (circleRoots(start, Vec2(dv.x() / speed, dv.y() / speed), R, roots, 0.0) == 0)
      return std::nullopt;
    roots[0] /= speed;
    roots[1] /= speed;
  }
  if (roots[0] >= 0.0 && roots[0] < roots[1] && lo + roots[0] < hi) return lo + roots[0];
  return std::nullopt;
}

Closest closestApproach(const Vec2& d0, const Vec2& dv, double lo, double hi) {
  const double a = dv.squaredNorm();
  double t = lo;
  if (a > 0.0) t = std::clamp(-d0.dot(dv) / a, lo, hi);
  if (!std::isfinite(t)) t = lo;
  return {(d0 + dv * t).norm(), t};
}

std::optional<double> firstOverlap(const Motion& a, double ra, const Motion& b, double rb,
                                   double tolerance) {
  const double lo = std::max(a.t0, b.t0);
  const double hi = std::min(a.t1, b.t1);
  if (lo > hi) return std::nullopt;
  const Vec2 d0 = a.at(lo) - b.at(lo);
  const Vec2 dv = a.v - b.v;
  auto t = firstOverlap(d0, dv, 0.0, hi - lo, ra + rb, tolerance);
  if (!t) return std::nullopt;
  return lo + *t;
}

Contact contactOf(const Motion& x, double ra, const Motion& y, double rb, double t) {
  const double lo = std::max(x.t0, y.t0);
  const double hi = std::min(x.t1, y.t1);
  const Vec2 d0 = x.at(lo) - y.at(lo);
  const Closest c = closestApproach(d0, x.v - y.v, 0.0, hi - lo);
  Contact contact;
  contact.t = t;
  contact.depth = ra + rb - c.distance;
  contact.deepestT = lo + c.t;
  contact.pa = x.at(contact.deepestT);
  contact.pb = y.at(contact.deepestT);
  return contact;
}

std::optional<Contact> firstContact(const Trajectory& a, double ra, const Trajectory& b,
                                    double rb) {
  const auto ma = motionsOf(a, kInfinity);
  const auto mb = motionsOf(b, kInfinity);
  std::size_t i = 0, j = 0;
  while (i < ma.size() && j < mb.size()) {
    const Motion& x = ma[i];
    const Motion& y = mb[j];
    if (auto t = firstOverlap(x, ra, y, rb)) return contactOf(x, ra, y, rb, *t);
    if (x.t1 < y.t1) {
      ++i;
    } else if (y.t1 < x.t1) {
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  return std::nullopt;
}

Interval forbiddenDepartures(const Vec2& from, const Vec2& to, double duration, double r,
                             const Motion& other, double rOther, double tolerance) {
  const double R = r + rOther - tolerance;
  const Interval none{0.0, 0.0};
  if (R <= 0.0) return none;
  const double D = std::max(duration, 0.0);
  const Vec2 v = D > 0.0 ? Vec2((to - from) / D) : Vec2::Zero();
  const Vec2& u = other.v;
  const double s0 = other.t0, s1 = other.t1;
  // Relative position at departure t0 and time since departure sigma:
  // d = c + w * sigma - u * t0, with sigma in [0, D] and t0 + sigma in [s0, s1].
  const Vec2 c = from - other.p0 + u * s0;
  const Vec2 w = v - u;

  if (!std::isfinite(s1)) {
    // A rest forever (u = 0): d depends on sigma alone.
    double roots[2];
    double sHi;
    if (c.squaredNorm() < R * R && (c + w * D).squaredNorm() < R * R) {
      sHi = D;
    } else if (circleRoots(c, w, R, roots) == 2 && roots[0] < roots[1] && roots[1] > 0.0 &&
               roots[0] < D) {
      sHi = std::min(roots[1], D);
    } else if (c.squaredNorm() < R * R) {
      sHi = D;  // D = 0 and resting inside
    } else {
      return none;
    }
    return {s0 - sHi, kInfinity};
  }

  double lo = kInfinity, hi = -kInfinity;
  auto consider = [&](double t0) {
    lo = std::min(lo, t0);
    hi = std::max(hi, t0);
  };
  auto inside = [&](double sigma, double t0) {
    return (c + w * sigma - u * t0).squaredNorm() < R * R;
  };
  // The parallelogram's vertices, (sigma, t0). With D = 0 it is the segment from the first to
  // the second, the other two vertices repeat those, the edges between them are points (no
  // crossing) and the tangent points below do not exist (det is 0): a resting disc, asked for
  // at every cell a wait is checked at, needs only the first two vertices and the two edges.
  const std::array<Vec2, 4> corner = {Vec2(0.0, s0), Vec2(0.0, s1), Vec2(D, s1 - D),
                                      Vec2(D, s0 - D)};
  const bool resting = D == 0.0;
  for (int k = 0; k < (resting ? 2 : 4); ++k) {
    if (inside(corner[k].x(), corner[k].y())) consider(corner[k].y());
  }
  // Where the circle boundary crosses each edge.
  for (int k = 0; k < 4; k += resting ? 2 : 1) {
    const Vec2& P = corner[k];
    const Vec2 E = corner[(k + 1) % 4] - P;
    const Vec2 d0 = c + w * P.x() - u * P.y();
    const Vec2 dd = w * E.x() - u * E.y();
    double roots[2];
    if (circleRoots(d0, dd, R, roots) == 2 && roots[0] < roots[1]) {
      for (double lambda : roots) {
        if (lambda >= 0.0 && lambda <= 1.0) consider(P.y() + lambda * E.y());
      }
    }
  }
  if (resting) return lo < hi ? Interval{lo, hi} : none;
  // Tangent points of the ellipse with lines of constant t0.
  const double det = w.x() * (-u.y()) - (-u.x()) * w.y();
  if (std::abs(det) > 1e-12) {
    // Inverse of M = [w, -u]; g is its second row.
    const Vec2 g = Vec2(-w.y(), w.x()) / det;
    const double gn = g.norm();
    for (double sign : {-1.0, 1.0}) {
      const Vec2 y = g * (sign * R / gn);
      const Vec2 rhs = y - c;
      const double sigma = (-u.y() * rhs.x() + u.x() * rhs.y()) / det;
      const double t0 = g.dot(rhs);
      if (sigma >= 0.0 && sigma <= D && t0 + sigma >= s0 && t0 + sigma <= s1) consider(t0);
    }
  }
  if (!(lo < hi)) return none;
  return {lo, hi};
}

}  // namespace wfsim

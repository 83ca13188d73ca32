#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace wfsim {

using Vec2 = Eigen::Vector2d;

// Two discs whose overlap depth is at most this are touching, not colliding: the validator and
// the physics judge contacts by it, and the tolerances below are fractions of it.
inline constexpr double kContactTolerance = 1e-6;

// Planners keep half of that tolerance in hand, so that float rounding in a plan never turns a
// planned touch into a reported contact.
inline constexpr double kPlanningTolerance = 0.5 * kContactTolerance;

inline constexpr double kDefaultRadius = 0.35355339059327373;  // sqrt(2) / 4
inline constexpr double kDefaultSpeed = 1.0;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Squared distance from p to the segment a-b.
inline double pointSegmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + d * s - p).squaredNorm();
}

// Squared distance between the segments a-b and c-d.
inline double segmentDistance2(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const Vec2 ab = b - a, cd = d - c;
  if (cross(ab, c - a) * cross(ab, d - a) < 0.0 && cross(cd, a - c) * cross(cd, b - c) < 0.0) {
    return 0.0;  // a proper crossing
  }
  return std::min(std::min(pointSegmentDistance2(a, c, d), pointSegmentDistance2(b, c, d)),
                  std::min(pointSegmentDistance2(c, a, b), pointSegmentDistance2(d, a, b)));
}

// Distance from the segment a-b to the axis-aligned box [lo, hi]; 0 when they meet.
double segmentBoxDistance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

}  // namespace wfsim

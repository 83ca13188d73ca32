#pragma once

#include <Eigen/Core>
#include <limits>

namespace wfsim {

using Vec2 = Eigen::Vector2d;

// Two discs whose overlap depth is at most this are touching, not colliding. Every collision
// decision in the project (planners, validator, physics) uses this one constant.
inline constexpr double kContactTolerance = 1e-6;

// Planners keep half of that tolerance in hand, so that float rounding in a plan never turns a
// planned touch into a reported contact.
inline constexpr double kPlanningTolerance = 0.5 * kContactTolerance;

inline constexpr double kDefaultRadius = 0.35355339059327373;  // sqrt(2) / 4
inline constexpr double kDefaultSpeed = 1.0;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace wfsim

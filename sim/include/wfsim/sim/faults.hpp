#pragma once

// Delays and slowdowns turn the planned trajectories into the ones the robots actually try to
// follow; the planned schedule stays untouched.

#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {

// The robot stops where it is at time `at` for `duration`, then carries on as planned.
Trajectory withStop(const Trajectory& trajectory, double at, double duration);

// Every waypoint time multiplied by `factor` (> 1 is slower).
Trajectory slowedDown(const Trajectory& trajectory, double factor);

// Slowdowns first (each agent in scenario order draws once from the Rng), then the delays in
// the given order. Throws InputError for an unknown agent or a value out of range.
Plan applyFaults(const Plan& plan, const SimOptions& options);

}  // namespace wfsim::sim

#pragma once

// Delays and slowdowns turn the planned trajectories into the ones the robots actually try to
// follow; the planned schedule stays untouched.

#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {

// The robot stops where it is at time `at` for `duration`, then carries on as planned.
Trajectory withStop(const Trajectory& trajectory, double at, double duration);

// Every waypoint time multiplied by `factor` (> 1 is slower).
Trajectory slowedDown(const Trajectory& trajectory, double factor);

// The stall before each move (consecutive waypoints at different places) of each agent, in
// scenario order: two draws per move from one Rng, so the same seed gives the same stalls to
// timed and ordered execution. 0 for a move without a stall. Throws InputError for values out of
// range.
std::vector<std::vector<double>> drawStalls(const Plan& plan, const Stalls& stalls);

// Every move waits for its stall first; everything after it is later by as much.
Trajectory withStalls(const Trajectory& trajectory, const std::vector<double>& stalls);

// Which agents a slowdown draws (one draw per agent in scenario order). Throws InputError for
// values out of range.
std::vector<bool> drawSlowdown(int agents, const Slowdown& slowdown);

// Throws InputError for a delay naming no agent or with a time or duration out of range.
void checkDelay(const Delay& delay, int agents);

// Timed execution: slowdowns first (each agent in scenario order draws once from the Rng), then
// stalls, then the delays in the given order. Throws InputError for an unknown agent or a value out
// of range.
Plan applyFaults(const Plan& plan, const SimOptions& options);

}  // namespace wfsim::sim

#pragma once

// The lifelong planners behind runLifelong, and what they share.

#include <vector>

#include "wfsim/lifelong.hpp"

namespace wfsim::lifelong {

// Token Passing on a well-formed problem (the caller has checked it).
LifelongRun runTokenPassing(const Scenario& scenario, const LifelongOptions& options);
// Lifelong PIBT (the caller has checked the robots move in unit steps).
LifelongRun runPibt(const Scenario& scenario, const LifelongOptions& options);

// The record of LoRR task `id`, revealed at t: the tasks file's lines in order, again and again.
inline TaskRecord revealedTask(const Scenario& s, std::size_t id, double t) {
  TaskRecord r;
  r.task = static_cast<int>(id % s.tasks.size());
  r.released = t;
  return r;
}

// CPU seconds of this thread: planning time unaffected by other processes taking the machine's
// cores (wall time is the run's total).
double threadSeconds();

// The value at quantile q of v (0 when empty).
double quantile(std::vector<double> v, double q);

// The trajectory up to time t, its last waypoint where it is at t.
Trajectory cutAt(const Trajectory& trajectory, double t);

}  // namespace wfsim::lifelong

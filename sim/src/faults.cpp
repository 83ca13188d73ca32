#include "wfsim/sim/faults.hpp"

#include <cmath>
#include <string>

#include "wfsim/errors.hpp"
#include "wfsim/rng.hpp"

namespace wfsim::sim {

Trajectory withStop(const Trajectory& trajectory, double at, double duration) {
  if (trajectory.empty() || duration <= 0.0 || at >= trajectory.endTime()) return trajectory;
  Trajectory out;
  const Vec2 stopAt = trajectory.positionAt(at);
  bool stopped = false;
  for (const Waypoint& w : trajectory.points) {
    if (w.t < at) {
      out.points.push_back(w);
      continue;
    }
    if (!stopped) {
      out.points.push_back({at, stopAt});
      out.points.push_back({at + duration, stopAt});
      stopped = true;
    }
    out.points.push_back({w.t + duration, w.p});
  }
  return out;
}

Trajectory slowedDown(const Trajectory& trajectory, double factor) {
  Trajectory out = trajectory;
  for (Waypoint& w : out.points) w.t *= factor;
  return out;
}

Plan applyFaults(const Plan& plan, const SimOptions& options) {
  Plan out = plan;
  const int n = static_cast<int>(out.schedule.size());
  if (options.slowdown) {
    const Slowdown& s = *options.slowdown;
    if (!(s.probability >= 0.0 && s.probability <= 1.0))
      throw InputError("--slowdown", "the probability must lie in [0, 1]");
    if (!(s.factor >= 1.0 && std::isfinite(s.factor)))
      throw InputError("--slowdown", "the factor must be a finite number >= 1");
    Rng rng(s.seed);
    for (AgentPlan& a : out.schedule) {
      if (rng.uniform() < s.probability) a.trajectory = slowedDown(a.trajectory, s.factor);
    }
  }
  for (const Delay& d : options.delays) {
    if (d.agent < 0 || d.agent >= n)
      throw InputError("--delay", "no agent with index " + std::to_string(d.agent));
    if (!(d.at >= 0.0 && std::isfinite(d.at)))
      throw InputError("--delay", "the time must be a finite number >= 0");
    if (!(d.duration >= 0.0 && std::isfinite(d.duration)))
      throw InputError("--delay", "the duration must be a finite number >= 0");
    Trajectory& tr = out.schedule[d.agent].trajectory;
    tr = withStop(tr, d.at, d.duration);
  }
  return out;
}

}  // namespace wfsim::sim

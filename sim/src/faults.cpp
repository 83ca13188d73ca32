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

std::vector<std::vector<double>> drawStalls(const Plan& plan, const Stalls& st) {
  if (!(st.probability >= 0.0 && st.probability <= 1.0))
    throw InputError("--stalls", "the probability must lie in [0, 1]");
  if (!(st.minDuration >= 0.0 && std::isfinite(st.minDuration) &&
        st.maxDuration >= st.minDuration && std::isfinite(st.maxDuration)))
    throw InputError("--stalls", "the durations must be finite numbers with 0 <= DMIN <= DMAX");
  Rng rng(st.seed);
  std::vector<std::vector<double>> out;
  for (const AgentPlan& a : plan.schedule) {
    std::vector<double>& moves = out.emplace_back();
    const auto& pts = a.trajectory.points;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (pts[i].p == pts[i - 1].p) continue;
      const double hit = rng.uniform();
      const double d = rng.uniform(st.minDuration, st.maxDuration);
      moves.push_back(hit < st.probability ? d : 0.0);
    }
  }
  return out;
}

Trajectory withStalls(const Trajectory& trajectory, const std::vector<double>& stalls) {
  Trajectory out;
  double shift = 0.0;
  std::size_t move = 0;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const Waypoint& w = trajectory.points[i];
    if (i > 0 && !(w.p == trajectory.points[i - 1].p)) {
      const double stall = move < stalls.size() ? stalls[move] : 0.0;
      ++move;
      if (stall > 0.0) {
        const Waypoint& from = trajectory.points[i - 1];
        out.points.push_back({from.t + shift + stall, from.p});
        shift += stall;
      }
    }
    out.points.push_back({w.t + shift, w.p});
  }
  return out;
}

std::vector<bool> drawSlowdown(int agents, const Slowdown& s) {
  if (!(s.probability >= 0.0 && s.probability <= 1.0))
    throw InputError("--slowdown", "the probability must lie in [0, 1]");
  if (!(s.factor >= 1.0 && std::isfinite(s.factor)))
    throw InputError("--slowdown", "the factor must be a finite number >= 1");
  Rng rng(s.seed);
  std::vector<bool> out(agents);
  for (int i = 0; i < agents; ++i) out[i] = rng.uniform() < s.probability;
  return out;
}

void checkDelay(const Delay& d, int agents) {
  if (d.agent < 0 || d.agent >= agents)
    throw InputError("--delay", "no agent with index " + std::to_string(d.agent));
  if (!(d.at >= 0.0 && std::isfinite(d.at)))
    throw InputError("--delay", "the time must be a finite number >= 0");
  if (!(d.duration >= 0.0 && std::isfinite(d.duration)))
    throw InputError("--delay", "the duration must be a finite number >= 0");
}

Plan applyFaults(const Plan& plan, const SimOptions& options) {
  Plan out = plan;
  const int n = static_cast<int>(out.schedule.size());
  if (options.slowdown) {
    const std::vector<bool> slowed = drawSlowdown(n, *options.slowdown);
    for (int i = 0; i < n; ++i) {
      AgentPlan& a = out.schedule[i];
      if (slowed[i]) a.trajectory = slowedDown(a.trajectory, options.slowdown->factor);
    }
  }
  if (options.stalls) {
    const auto stalls = drawStalls(plan, *options.stalls);
    for (int i = 0; i < n; ++i)
      out.schedule[i].trajectory = withStalls(out.schedule[i].trajectory, stalls[i]);
  }
  for (const Delay& d : options.delays) {
    checkDelay(d, n);
    Trajectory& tr = out.schedule[d.agent].trajectory;
    tr = withStop(tr, d.at, d.duration);
  }
  return out;
}

}  // namespace wfsim::sim

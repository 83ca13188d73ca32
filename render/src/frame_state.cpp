#include "wfsim/render/frame_state.hpp"

#include <algorithm>
#include <limits>

namespace wfsim::render {
namespace {

bool samePlace(const Vec2& a, const Vec2& b) {
  return (a - b).cwiseAbs().maxCoeff() <= 1e-9;
}

}  // namespace

bool waitingAt(const Trajectory& trajectory, double t) {
  const auto& pts = trajectory.points;
  if (pts.empty() || t >= trajectory.arrivalTime()) return false;
  if (t < pts.front().t) return true;
  // The piece [pts[i].t, pts[i + 1].t) holding t.
  auto it = std::upper_bound(pts.begin(), pts.end(), t,
                             [](double value, const Waypoint& w) { return value < w.t; });
  if (it == pts.begin() || it == pts.end()) return false;
  return samePlace((it - 1)->p, it->p);
}

double planEndTime(const Plan& plan) {
  double end = 0.0;
  for (const AgentPlan& a : plan.schedule) end = std::max(end, a.trajectory.endTime());
  return end;
}

double departureTime(const Trajectory& trajectory) {
  const auto& pts = trajectory.points;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    if (!samePlace(pts[k].p, pts.front().p)) return pts[k - 1].t;
  }
  return std::numeric_limits<double>::infinity();
}

FrameState frameStateAt(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                        double t) {
  FrameState s;
  s.t = t;
  const int n = static_cast<int>(scenario.agents.size());
  s.robots.resize(n);
  for (int i = 0; i < n; ++i) {
    RobotState& r = s.robots[i];
    const Agent& agent = scenario.agents[i];
    const Trajectory* traj =
        i < static_cast<int>(plan.schedule.size()) ? &plan.schedule[i].trajectory : nullptr;
    if (!traj || traj->empty()) {
      r.position = centerOf(agent.start);
      r.finished = agent.start == agent.goal;
    } else {
      r.position = traj->positionAt(t);
      r.finished = t >= traj->arrivalTime() && samePlace(r.position, centerOf(agent.goal));
      r.waiting = !r.finished && waitingAt(*traj, t);
    }
    if (r.finished) ++s.finished;
  }
  if (!contacts) return s;
  for (const sim::HoldRecord& h : contacts->holds) {
    if (h.start <= t && t < h.end && h.agent >= 0 && h.agent < n)
      s.robots[h.agent].heldBy = h.waitsFor;
  }
  s.haveContacts = true;
  for (const sim::ContactRecord& c : contacts->contacts) {
    if (c.start > t) continue;
    ++s.contactsSoFar;
    const double redUntil = std::max(c.end, c.start + kMinContactShow);
    if (t <= redUntil) {
      for (int agent : {c.a, c.b}) {
        if (agent >= 0 && agent < n) s.robots[agent].inContact = true;
      }
    }
    if (t <= redUntil + kContactHold) {
      const double strength = t <= redUntil ? 1.0 : 1.0 - (t - redUntil) / kContactHold;
      s.markers.push_back({c.position, strength, c.a, c.b});
    }
  }
  return s;
}

}  // namespace wfsim::render

#include "wfsim/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wfsim/collision.hpp"
#include "wfsim/grid_search.hpp"

namespace wfsim {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string point(const Vec2& p) {
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")";
}

void checkShape(const Agent& agent, const Trajectory& tr, ValidationReport& report) {
  const std::string who = "agent '" + agent.name + "'";
  const auto& pts = tr.points;
  if (pts.empty()) {
    report.errors.push_back(who + " has no waypoints");
    return;
  }
  if (std::abs(pts.front().t) > 1e-9)
    report.errors.push_back(who + " starts at t = " + fmt(pts.front().t) + ", not 0");
  if ((pts.front().p - centerOf(agent.start)).norm() > 1e-6) {
    report.errors.push_back(who + " starts at " + point(pts.front().p) + ", not at its start " +
                            point(centerOf(agent.start)));
  }
  if ((pts.back().p - centerOf(agent.goal)).norm() > 1e-6) {
    report.errors.push_back(who + " ends at " + point(pts.back().p) + ", not at its goal " +
                            point(centerOf(agent.goal)));
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dt = pts[i].t - pts[i - 1].t;
    const double dist = (pts[i].p - pts[i - 1].p).norm();
    if (dt < 0.0) {
      report.errors.push_back(who + ": time goes back at waypoint " + std::to_string(i) +
                              " (t = " + fmt(pts[i].t) + ")");
    } else if (dist > agent.speed * dt * (1.0 + 1e-9) + 1e-9) {
      report.errors.push_back(who + ": waypoint " + std::to_string(i) + " at t = " + fmt(pts[i].t) +
                              " needs speed " + fmt(dt > 0 ? dist / dt : kInfinity) + ", above " +
                              fmt(agent.speed));
    }
  }
}

}  // namespace

ValidationReport validatePlan(const Scenario& scenario, const Plan& plan) {
  ValidationReport report;
  const std::size_t n = scenario.agents.size();
  for (std::size_t i = 0; i < n && i < plan.schedule.size(); ++i) {
    checkShape(scenario.agents[i], plan.schedule[i].trajectory, report);
  }
  // Walls and the map border.
  for (std::size_t i = 0; i < n && i < plan.schedule.size(); ++i) {
    const Agent& agent = scenario.agents[i];
    const auto& pts = plan.schedule[i].trajectory.points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2& a = pts[k].p;
      const Vec2& b = pts[std::min(k + 1, pts.size() - 1)].p;
      const WallPenetration w = wallPenetration(scenario.map, a, b, agent.radius, nullptr);
      if (w.depth > kContactTolerance) {
        Conflict c;
        c.a = static_cast<int>(i);
        c.t = pts[k].t;
        c.pa = a;
        c.pb = centerOf(w.cell);
        c.depth = w.depth;
        report.conflicts.push_back(c);
        break;  // one wall conflict per agent is enough to act on
      }
    }
  }
  // Agent pairs: bucket every piece by (time slot, cell) and test only pairs that share a bucket.
  double horizon = 0.0;
  for (const AgentPlan& a : plan.schedule) horizon = std::max(horizon, a.trajectory.endTime());
  const double slot = 1.0;
  const int w = scenario.map.width() + 2;  // one ring of cells outside the map
  std::vector<std::pair<long long, int>> filed;
  for (std::size_t i = 0; i < n && i < plan.schedule.size(); ++i) {
    const double r = scenario.agents[i].radius;
    for (const Motion& m : motionsOf(plan.schedule[i].trajectory, horizon + slot)) {
      const long long k0 = static_cast<long long>(std::floor(m.t0 / slot));
      const long long k1 = static_cast<long long>(std::floor(m.t1 / slot));
      for (long long k = k0; k <= k1; ++k) {
        const double ta = std::max(m.t0, k * slot), tb = std::min(m.t1, (k + 1) * slot);
        const Vec2 pa = m.at(ta), pb = m.at(tb);
        const Vec2 lo = pa.cwiseMin(pb).array() - r, hi = pa.cwiseMax(pb).array() + r;
        const int x0 = std::clamp(static_cast<int>(std::floor(lo.x() + 0.5)), -1, w - 2);
        const int x1 = std::clamp(static_cast<int>(std::floor(hi.x() + 0.5)), -1, w - 2);
        const int y0 =
            std::clamp(static_cast<int>(std::floor(lo.y() + 0.5)), -1, scenario.map.height());
        const int y1 =
            std::clamp(static_cast<int>(std::floor(hi.y() + 0.5)), -1, scenario.map.height());
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            const long long cell = static_cast<long long>(y + 1) * w + (x + 1);
            filed.emplace_back(k * (static_cast<long long>(w) * (scenario.map.height() + 2)) + cell,
                               static_cast<int>(i));
          }
        }
      }
    }
  }
  std::sort(filed.begin(), filed.end());
  filed.erase(std::unique(filed.begin(), filed.end()), filed.end());
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t s = 0; s < filed.size();) {
    std::size_t e = s;
    while (e < filed.size() && filed[e].first == filed[s].first) ++e;
    for (std::size_t p = s; p < e; ++p) {
      for (std::size_t q = p + 1; q < e; ++q) pairs.emplace_back(filed[p].second, filed[q].second);
    }
    s = e;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [i, j] : pairs) {
    const auto contact = firstContact(plan.schedule[i].trajectory, scenario.agents[i].radius,
                                      plan.schedule[j].trajectory, scenario.agents[j].radius);
    if (!contact) continue;
    Conflict c;
    c.a = i;
    c.b = j;
    c.t = contact->t;
    c.pa = plan.schedule[i].trajectory.positionAt(contact->t);
    c.pb = plan.schedule[j].trajectory.positionAt(contact->t);
    c.depth = contact->depth;
    report.conflicts.push_back(c);
  }
  std::sort(report.conflicts.begin(), report.conflicts.end(),
            [](const Conflict& x, const Conflict& y) { return x.t < y.t; });

  report.flowtime = flowtimeOf(plan);
  report.makespan = makespanOf(plan);
  auto compare = [&](const char* key, double actual) {
    const StatValue* v = plan.stats.find(key);
    if (!v) return;
    const double claimed = plan.stats.number(key, actual);
    if (std::abs(claimed - actual) > 1e-6 * std::max(1.0, std::abs(actual))) {
      report.warnings.push_back(std::string("statistics '") + key + "' says " + fmt(claimed) +
                                ", the schedule gives " + fmt(actual));
    }
  };
  compare("flowtime", report.flowtime);
  compare("makespan", report.makespan);
  return report;
}

std::string describe(const Conflict& c, const Scenario& scenario) {
  const std::string a = "'" + scenario.agents[c.a].name + "'";
  if (c.b < 0) {
    return "agent " + a + " hits the blocked cell " + point(c.pb) + " at t = " + fmt(c.t) +
           " from " + point(c.pa) + ", depth " + fmt(c.depth);
  }
  return "agents " + a + " and '" + scenario.agents[c.b].name + "' collide at t = " + fmt(c.t) +
         ": " + point(c.pa) + " and " + point(c.pb) + ", overlap depth " + fmt(c.depth);
}

}  // namespace wfsim

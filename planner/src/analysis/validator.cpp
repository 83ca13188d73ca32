#include "wfsim/validator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "wfsim/collision.hpp"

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

// Every check of a schedule's shape has the one tolerance of the model (kContactTolerance, the
// overlap that is still a touch): a position within it of where it should be is there.
constexpr double kTolerance = kContactTolerance;

// A lifelong robot (anyGoal) ends wherever its last task or parking move left it.
void checkShape(const Agent& agent, const Trajectory& tr, ValidationReport& report, bool anyGoal) {
  const std::string who = "agent '" + agent.name + "'";
  const auto& pts = tr.points;
  if (pts.empty()) {
    report.errors.push_back(who + " has no waypoints");
    return;
  }
  if (std::abs(pts.front().t) > kTolerance)
    report.errors.push_back(who + " starts at t = " + fmt(pts.front().t) + ", not 0");
  if ((pts.front().p - centerOf(agent.start)).norm() > kTolerance) {
    report.errors.push_back(who + " starts at " + point(pts.front().p) + ", not at its start " +
                            point(centerOf(agent.start)));
  }
  if (!anyGoal && (pts.back().p - centerOf(agent.goal)).norm() > kTolerance) {
    report.errors.push_back(who + " ends at " + point(pts.back().p) + ", not at its goal " +
                            point(centerOf(agent.goal)));
  }
  // The speed limit with the same tolerance: a follower that moves at most at the agent's speed
  // goes as close to each waypoint as it can, and must come within the tolerance of it. Rounding
  // in each waypoint passes; many small excesses do not add up to a jump, since the follower's lag
  // grows only on a move above the speed (and then that move is the one reported).
  Vec2 follower = pts.front().p;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double dt = pts[i].t - pts[i - 1].t;
    if (dt < 0.0) {
      report.errors.push_back(who + ": time goes back at waypoint " + std::to_string(i) +
                              " (t = " + fmt(pts[i].t) + ")");
      follower = pts[i].p;
      continue;
    }
    const Vec2 gap = pts[i].p - follower;
    const double reach = agent.speed * dt;
    follower = gap.norm() <= reach ? pts[i].p : Vec2(follower + gap * (reach / gap.norm()));
    if ((pts[i].p - follower).norm() > kTolerance) {
      const double dist = (pts[i].p - pts[i - 1].p).norm();
      report.errors.push_back(who + ": waypoint " + std::to_string(i) + " at t = " + fmt(pts[i].t) +
                              " needs speed " + fmt(dt > 0 ? dist / dt : kInfinity) + ", above " +
                              fmt(agent.speed));
      follower = pts[i].p;  // one report per excess, then on from the waypoint
    }
  }
}

// Waypoints farther than this outside the map are an error of their own; the geometric checks
// then skip that agent, so that their work stays bounded by the map.
bool leavesTheMap(const Scenario& s, const Agent& agent, const Trajectory& tr,
                  ValidationReport& report) {
  const double m = 1.0 + agent.radius;
  for (std::size_t k = 0; k < tr.points.size(); ++k) {
    const Vec2& p = tr.points[k].p;
    if (!(p.x() >= -m && p.y() >= -m && p.x() <= s.map.width() - 1 + m &&
          p.y() <= s.map.height() - 1 + m)) {
      report.errors.push_back("agent '" + agent.name + "' leaves the map at waypoint " +
                              std::to_string(k) + " " + point(p));
      return true;
    }
  }
  return false;
}

// One stretch of an agent's motion filed under one bucket of the pair test.
struct Filed {
  long long bucket;
  double t0, t1;
  int agent;
  int motion;  // its piece in the agent's motionsOf
  bool operator<(const Filed& o) const {
    return bucket != o.bucket ? bucket < o.bucket : t0 < o.t0;
  }
};

// The first contact of every pair of agents that touch, as firstContact finds it. Every piece
// is cut along its path into stretches of at most one bucket (a square of side g >= the widest
// disc), each filed with its own time window under the buckets its swept disc may reach; two
// discs that overlap at t have stretches in a common bucket whose windows hold t. So the pieces
// of two agents that share a bucket with overlapping windows are all the piece pairs that can
// overlap, and each such pair is tested in closed form; of a pair of agents' overlapping piece
// pairs the first in firstContact's walk (whose windows follow one another in time) is the one
// whose common window starts first. The work grows with the paths' lengths and the crowding,
// never with how long an agent waits or rests (a rest is one stretch with an endless window) or
// with how many agents pass near each other at other times, and no time is rounded to a slot.
std::vector<std::pair<std::pair<int, int>, Contact>> pairContacts(const Scenario& s,
                                                                  const Plan& plan,
                                                                  const std::vector<bool>& skip) {
  const std::size_t n = std::min(s.agents.size(), plan.schedule.size());
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, s.agents[i].radius);
  const double g = std::max(1.0, 2.0 * rmax);
  const double margin = 2.0 + 2.0 * rmax;  // beyond every accepted waypoint's disc
  const double x0 = -margin, y0 = -margin;
  const long long nx = static_cast<long long>(std::ceil((s.map.width() + 2 * margin) / g)) + 1;
  const long long ny = static_cast<long long>(std::ceil((s.map.height() + 2 * margin) / g)) + 1;
  auto bucketOf = [&](double v, double origin, long long count) {
    return std::clamp(static_cast<long long>(std::floor((v - origin) / g)), 0LL, count - 1);
  };
  auto bucketRange = [&](const Vec2& pa, const Vec2& pb, double r) {
    const Vec2 lo = pa.cwiseMin(pb).array() - r, hi = pa.cwiseMax(pb).array() + r;
    return std::array<long long, 4>{bucketOf(lo.x(), x0, nx), bucketOf(hi.x(), x0, nx),
                                    bucketOf(lo.y(), y0, ny), bucketOf(hi.y(), y0, ny)};
  };
  std::vector<std::vector<Motion>> motions(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!skip[i]) motions[i] = motionsOf(plan.schedule[i].trajectory, kInfinity);
  }
  // Calls visit(agent, motion, pa, pb, ta, tb, r) for every stretch of every checked agent.
  auto forEachStretch = [&](auto&& visit) {
    for (std::size_t i = 0; i < n; ++i) {
      if (skip[i]) continue;
      const double r = s.agents[i].radius;
      const std::vector<Motion>& ms = motions[i];
      for (std::size_t k = 0; k < ms.size(); ++k) {
        const Motion& m = ms[k];
        const int agent = static_cast<int>(i), motion = static_cast<int>(k);
        const Vec2 a = m.p0;
        if (m.v.isZero() || !std::isfinite(m.t1)) {
          visit(agent, motion, a, a, m.t0, m.t1, r);
          continue;
        }
        const Vec2 b = m.at(m.t1);
        const int pieces = std::max(static_cast<int>(std::ceil((b - a).norm() / g)), 1);
        for (int q = 0; q < pieces; ++q) {
          const double fa = static_cast<double>(q) / pieces;
          const double fb = static_cast<double>(q + 1) / pieces;
          const double ta = m.t0 + (m.t1 - m.t0) * fa;
          const double tb = q + 1 == pieces ? m.t1 : m.t0 + (m.t1 - m.t0) * fb;
          visit(agent, motion, a + (b - a) * fa, a + (b - a) * fb, ta, tb, r);
        }
      }
    }
  };
  // Counted first: the table is the validator's largest allocation, and growing it cost a third
  // of the time on 1000-robot plans (copies and fresh pages).
  std::size_t entries = 0;
  forEachStretch([&](int, int, const Vec2& pa, const Vec2& pb, double, double, double r) {
    const auto [bx0, bx1, by0, by1] = bucketRange(pa, pb, r);
    entries += static_cast<std::size_t>((bx1 - bx0 + 1) * (by1 - by0 + 1));
  });
  std::vector<Filed> filed;
  filed.reserve(entries);
  forEachStretch(
      [&](int agent, int motion, const Vec2& pa, const Vec2& pb, double ta, double tb, double r) {
        const auto [bx0, bx1, by0, by1] = bucketRange(pa, pb, r);
        for (long long by = by0; by <= by1; ++by) {
          for (long long bx = bx0; bx <= bx1; ++bx)
            filed.push_back({by * nx + bx, ta, tb, agent, motion});
        }
      });
  std::sort(filed.begin(), filed.end());
  // By pair: the overlapping piece pair whose common window starts first.
  struct First {
    double lo;
    int mi, mj;
    double t;
  };
  std::unordered_map<long long, First> first;
  std::vector<const Filed*> active;
  for (std::size_t begin = 0; begin < filed.size();) {
    std::size_t end = begin;
    while (end < filed.size() && filed[end].bucket == filed[begin].bucket) ++end;
    active.clear();
    for (std::size_t e = begin; e < end; ++e) {
      const Filed& f = filed[e];
      std::erase_if(active, [&](const Filed* x) { return x->t1 < f.t0; });
      for (const Filed* x : active) {
        if (x->agent == f.agent) continue;
        const Filed& a = x->agent < f.agent ? *x : f;
        const Filed& b = x->agent < f.agent ? f : *x;
        const Motion& ma = motions[a.agent][a.motion];
        const Motion& mb = motions[b.agent][b.motion];
        const double lo = std::max(ma.t0, mb.t0);
        const long long key = static_cast<long long>(a.agent) * static_cast<long long>(n) + b.agent;
        const auto it = first.find(key);
        if (it != first.end() && it->second.lo <= lo) continue;  // a piece pair before it overlaps
        const std::optional<double> t =
            firstOverlap(ma, s.agents[a.agent].radius, mb, s.agents[b.agent].radius);
        if (!t) continue;
        if (it == first.end()) {
          first.emplace(key, First{lo, a.motion, b.motion, *t});
        } else {
          it->second = First{lo, a.motion, b.motion, *t};
        }
      }
      active.push_back(&f);
    }
    begin = end;
  }
  std::vector<std::pair<std::pair<int, int>, Contact>> out;
  out.reserve(first.size());
  for (const auto& [key, f] : first) {
    const int i = static_cast<int>(key / static_cast<long long>(n));
    const int j = static_cast<int>(key % static_cast<long long>(n));
    out.push_back({{i, j},
                   contactOf(motions[i][f.mi], s.agents[i].radius, motions[j][f.mj],
                             s.agents[j].radius, f.t)});
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return out;
}

}  // namespace

ValidationReport validatePlan(const Scenario& scenario, const Plan& plan) {
  ValidationReport report;
  const std::size_t n = std::min(scenario.agents.size(), plan.schedule.size());
  std::vector<bool> skip(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    checkShape(scenario.agents[i], plan.schedule[i].trajectory, report, scenario.lifelong);
    skip[i] = leavesTheMap(scenario, scenario.agents[i], plan.schedule[i].trajectory, report);
  }
  // Walls and the map border.
  for (std::size_t i = 0; i < n; ++i) {
    if (skip[i]) continue;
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
  for (const auto& [pair, contact] : pairContacts(scenario, plan, skip)) {
    const auto [i, j] = pair;
    Conflict c;
    c.a = i;
    c.b = j;
    c.t = contact.t;
    c.pa = plan.schedule[i].trajectory.positionAt(contact.t);
    c.pb = plan.schedule[j].trajectory.positionAt(contact.t);
    c.depth = contact.depth;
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

std::vector<std::string> scheduleErrors(const Scenario& scenario, const Plan& plan) {
  ValidationReport report;
  const std::size_t n = std::min(scenario.agents.size(), plan.schedule.size());
  for (std::size_t i = 0; i < n; ++i) {
    checkShape(scenario.agents[i], plan.schedule[i].trajectory, report, scenario.lifelong);
    leavesTheMap(scenario, scenario.agents[i], plan.schedule[i].trajectory, report);
  }
  return report.errors;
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

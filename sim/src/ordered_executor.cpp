#include "ordered_executor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wfsim::sim {

namespace {

// A robot that neither stalls, nor waits for its schedule, nor moves for this long is stuck.
constexpr int kMaxEventsPerStep = 100000;
// Physical mode: the share of the body's acceleration and speed limits the reference uses.
constexpr double kProfileShare = 0.75;
// A body this close to its resting reference has caught up with it.
constexpr double kCaughtUp = 1e-3;
// The executed motion is written as pieces, exact to this (cells of progress): 1e4 times the
// rounding of a progress of a few hundred cells, and 1e-4 of the depth a held follower keeps in
// hand (kContactTolerance - kOrderTolerance), so that the file validates as the motion did.
constexpr double kMergeTolerance = 1e-10;

// Whether the path turns (or goes back) at its vertex q, 0 < q < segments().
bool turnsAt(const ProgressPath& path, int q) {
  const Vec2 in = path.vertex(q) - path.vertex(q - 1), out = path.vertex(q + 1) - path.vertex(q);
  return std::abs(in.x() * out.y() - in.y() * out.x()) > 1e-9 * in.norm() * out.norm() ||
         in.dot(out) <= 0.0;
}

// The highest speed for the coming step of length dt from which a robot can still slow down, by
// at most dv a step, to at most w within the distance D ahead. The body drives one velocity a
// step, so this is exact in discrete time, not the continuous v^2 / 2a (which a body sampled at
// the step rate overshoots by about a dt^2): the steps at speeds u, u - dv, u - 2 dv, ... above w
// must all end within D, that is dt * (n w + dv n (n + 1) / 2) <= D with n of them in full.
double brakingSpeed(double D, double w, double dv, double dt) {
  if (!(D > 0.0)) return w;
  const double room = D / dt;
  auto fits = [&](double n) { return n * w + dv * n * (n + 1.0) / 2.0 <= room; };
  if (!fits(1.0)) return std::max(w, room);  // within one step (also without a limit, dv = inf)
  const double b = w + 0.5 * dv;
  double n = std::floor((std::sqrt(b * b + 2.0 * dv * room) - b) / dv);
  // The root is off by rounding only (and beyond 2^53 steps, n + 1 is n).
  for (int k = 0; k < 3 && n > 1.0 && !fits(n); ++k) n -= 1.0;
  for (int k = 0; k < 3 && fits(n + 1.0); ++k) n += 1.0;
  return std::max(w, (room + dv * n * (n + 1.0) / 2.0) / (n + 1.0));
}

}  // namespace

OrderedExecutor::OrderedExecutor(const DependencyGraph& graph,
                                 std::vector<RobotDisturbance> disturbances, Limits limits)
    : graph_(graph), dist_(std::move(disturbances)), limits_(limits) {
  const int n = graph.robots();
  dist_.resize(n);
  robots_.resize(n);
  knots_.resize(n);
  openHold_.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    RobotDisturbance& d = dist_[i];
    d.stalls.resize(std::max(graph.path(i).segments(), 0), 0.0);
    std::stable_sort(d.delays.begin(), d.delays.end(),
                     [](const Delay& a, const Delay& b) { return a.at < b.at; });
    own_.push_back(d.factor == 1.0 ? graph.planned(i) : graph.planned(i).scaled(d.factor));
    knots_[i].knots.push_back({0.0, 0.0});
    position_.push_back(graph.path(i).position(0.0));
  }
  positionHint_.assign(n, 0);
  knotPending_.assign(n, 0);
  done_ = true;
  for (int i = 0; i < n; ++i) done_ = done_ && reached(i);
  // Followers per leader, each once (a counting sort of the dependencies by leader).
  const std::vector<Dependency>& deps = graph.dependencies();
  std::vector<std::vector<int>> by(n);
  for (const Dependency& d : deps) by[d.leader].push_back(d.follower);
  followerStart_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    std::sort(by[i].begin(), by[i].end());
    by[i].erase(std::unique(by[i].begin(), by[i].end()), by[i].end());
    followerStart_[i + 1] = followerStart_[i] + static_cast<int>(by[i].size());
    followers_.insert(followers_.end(), by[i].begin(), by[i].end());
  }
  cacheBound_.assign(n, -kInfinity);
  cacheEnd_.assign(n, -kInfinity);
  cacheValid_.assign(n, 0);
  lastLagging_.assign(n, 0);
  minCritical_.assign(deps.size(), std::numeric_limits<double>::quiet_NaN());
}

bool OrderedExecutor::wantsToLeave(int i, Robot& r, double t) const {
  return own_[i].depart(r.s, r.progressHint) <= t;
}

bool OrderedExecutor::advanceOnPiece(int i, Robot& r, double t0, double t1, double& s1) const {
  // Followed the same piece last step (so r.s is exactly on it at t0) and nothing is due.
  if (knotPending_[i] && t0 == lastTime_ && t1 < r.pieceUntil) {
    s1 = r.piece.at(t1);
    return true;
  }
  const RobotDisturbance& d = dist_[i];
  if (d.factor != 1.0 || t0 < r.pausedUntil) return false;
  const double nextDelay = r.nextDelay < d.delays.size() ? d.delays[r.nextDelay].at : kInfinity;
  if (nextDelay < t1) return false;
  const std::optional<PlannedProgress::Piece> piece = own_[i].pieceHolding(t0, t1, r.timeHint);
  if (!piece || r.s != piece->at(t0)) return false;
  // Moving from a vertex (rounding can leave it there just after the knot): a stall may be due.
  if (piece->s1 != piece->s0) {
    const ProgressPath& path = graph_.path(i);
    const int m = path.segmentAt(r.s, r.segmentHint);
    if (r.s == path.start(m) && m >= r.nextStall) return false;
  }
  r.piece = *piece;
  r.pieceUntil = std::min(piece->t1, nextDelay);
  s1 = piece->at(t1);
  return true;
}

bool OrderedExecutor::advanceDriving(int i, Robot& r, double t0, double t1, double& s1) const {
  // The first pass of advanceExact, for the two cases that end it at t1 (limit kInfinity): the
  // robot stalled or delayed the whole step, or behind its schedule inside a segment, driving at
  // the segment's speed without reaching its end. The same tests and arithmetic, so the same
  // motion, without copying the robot's state or collecting its knots.
  const RobotDisturbance& d = dist_[i];
  const double nextDelay = r.nextDelay < d.delays.size() ? d.delays[r.nextDelay].at : kInfinity;
  if (!(nextDelay > t1)) return false;
  if (t0 < r.pausedUntil) {
    if (!(t1 <= r.pausedUntil)) return false;
    s1 = r.s;
    return true;
  }
  const ProgressPath& path = graph_.path(i);
  const PlannedProgress& own = own_[i];
  const double end = path.length();
  if (r.s >= end || !wantsToLeave(i, r, t0)) return false;
  const int m = path.segmentAt(r.s, r.segmentHint);
  // At a vertex a stall may be due.
  if (r.s == path.start(m) || r.s == own.at(t0, r.timeHint)) return false;
  const double c = path.speed(m) / d.factor;
  const double target = path.start(m + 1);
  const double reach = t0 + (target - r.s) / c;
  if (!(t1 < reach)) return false;
  double s = std::min(target, r.s + c * (t1 - t0));
  s = std::max(r.s, std::min(s, own.at(t1, r.timeHint)));
  if (s >= end) return false;  // arriving: advanceExact records the time
  s1 = s;
  return true;
}

bool OrderedExecutor::advanceExact(int i, Robot& r, double t0, double t1, double limit,
                                   std::vector<Knot>* out, bool& wanted) const {
  const ProgressPath& path = graph_.path(i);
  const PlannedProgress& own = own_[i];
  const RobotDisturbance& d = dist_[i];
  const double end = path.length();
  bool onPlan = d.factor == 1.0 && r.s == own.at(t0, r.timeHint);
  wanted = false;
  double cur = t0;
  auto push = [&] {
    if (out) out->push_back({cur, r.s});
  };
  for (int guard = 0; cur < t1 && guard < kMaxEventsPerStep; ++guard) {
    while (r.nextDelay < d.delays.size() && d.delays[r.nextDelay].at <= cur) {
      const Delay& delay = d.delays[r.nextDelay++];
      if (delay.duration > 0.0) {
        r.pausedUntil = std::max(r.pausedUntil, delay.at) + delay.duration;
        onPlan = false;
      }
    }
    const double nextDelay = r.nextDelay < d.delays.size() ? d.delays[r.nextDelay].at : kInfinity;
    if (cur < r.pausedUntil) {  // stalled or delayed
      onPlan = false;
      cur = std::min({t1, r.pausedUntil, nextDelay});
      push();
      continue;
    }
    if (r.s >= end) break;
    if (!wantsToLeave(i, r, cur)) {  // the schedule waits here
      cur = std::min({t1, own.depart(r.s, r.progressHint), nextDelay});
      push();
      continue;
    }
    if (r.s >= limit) {
      wanted = true;
      onPlan = false;
      break;
    }
    const int m = path.segmentAt(r.s, r.segmentHint);
    if (r.s == path.start(m) && m >= r.nextStall) {
      r.nextStall = m + 1;
      if (d.stalls[m] > 0.0) {
        r.pausedUntil = cur + d.stalls[m];
        onPlan = false;
        continue;
      }
    }
    const double planned = own.at(cur, r.timeHint);
    if (r.s == planned) {
      // On its schedule: follow it to its next knot, which is a vertex or the end of a wait.
      double next = std::min({t1, own.nextKnotAfter(cur, r.timeHint), nextDelay});
      double s = own.at(next, r.timeHint);
      if (s > limit) {
        next = std::clamp(own.timeAt(limit, cur, r.timeHint), cur, next);
        s = limit;
        onPlan = false;
      }
      cur = next;
      r.s = s;
    } else {
      // Behind its schedule: drive on at the segment's planned speed, no further than the
      // schedule, the segment's end or the limit.
      onPlan = false;
      const double c = path.speed(m) / d.factor;
      const double target = std::min(path.start(m + 1), limit);
      const double reach = cur + (target - r.s) / c;
      const double next = std::min({t1, reach, nextDelay});
      double s = next >= reach ? target : std::min(target, r.s + c * (next - cur));
      s = std::max(r.s, std::min(s, own.at(next, r.timeHint)));
      cur = next;
      r.s = s;
    }
    if (r.s >= end && out) r.arrival = cur;
    push();
  }
  // Held or at the goal for the rest of the step.
  if (cur < t1) {
    cur = t1;
    push();
  }
  return onPlan;
}

void OrderedExecutor::advanceProfile(int i, Robot& r, double t0, double t1, double limit,
                                     double slack, bool& wanted) const {
  const ProgressPath& path = graph_.path(i);
  const PlannedProgress& own = own_[i];
  const RobotDisturbance& d = dist_[i];
  const double end = path.length(), dt = t1 - t0;
  // The reference keeps a margin of the body's limits, so that the body can also correct its
  // error while it follows.
  const double dv = limits_.maxAccel > 0.0 ? kProfileShare * limits_.maxAccel * dt : kInfinity;
  const double vmax = limits_.maxSpeed > 0.0 ? kProfileShare * limits_.maxSpeed : kInfinity;
  wanted = false;
  while (r.nextDelay < d.delays.size() && d.delays[r.nextDelay].at <= t0) {
    const Delay& delay = d.delays[r.nextDelay++];
    if (delay.duration > 0.0) r.pausedUntil = std::max(r.pausedUntil, delay.at) + delay.duration;
  }
  if (r.halting) {
    // Arrived at its stop last step: stands for this one, so that the velocity changes by at
    // most dv a step even where the path turns.
    r.halting = false;
    r.rate = 0.0;
    return;
  }
  if (path.segments() == 0 || (r.s >= end && r.rate == 0.0)) return;
  const int m = path.segmentAt(r.s, r.segmentHint);
  const bool atVertex = r.s == path.start(m);
  const bool paused = t0 < r.pausedUntil;
  if (!paused && r.rate == 0.0) {
    // Stopped at a turn: move on once the body has caught up, or it would cut the corner.
    if (!wantsToLeave(i, r, t0) || slack > kCaughtUp) return;
    if (r.s >= limit) {
      wanted = true;
      return;
    }
    if (atVertex && m >= r.nextStall) {
      r.nextStall = m + 1;
      if (d.stalls[m] > 0.0) {
        r.pausedUntil = t0 + d.stalls[m];
        return;
      }
    }
  }
  // The speed for this step: up by at most dv, and low enough to slow down in time, dv a step,
  // for every place ahead with a lower speed: the next place the robot must stand still at (a
  // turn, a stall to come, a wait of its schedule, its goal, or the dependencies' limit) and each
  // vertex before it where the planned speed drops.
  const double cruise = std::min(vmax, path.speed(m) / d.factor);
  double speed = paused ? std::max(0.0, r.rate - dv) : std::min(r.rate + dv, cruise);
  double stop = end;
  for (int q = m + 1; q < path.segments(); ++q) {
    if (turnsAt(path, q) || (q >= r.nextStall && d.stalls[q] > 0.0) ||
        own.depart(path.start(q)) > t1) {
      stop = path.start(q);
      break;
    }
    const double slower = std::min(vmax, path.speed(q) / d.factor);
    if (slower < speed) speed = std::min(speed, brakingSpeed(path.start(q) - r.s, slower, dv, dt));
  }
  stop = std::min(stop, limit);
  speed = std::min(speed, brakingSpeed(stop - r.s, 0.0, dv, dt));
  double s = std::min({r.s + speed * dt, own.at(t1, r.timeHint), end});
  wanted = s > limit;
  if (s >= stop) s = stop;
  s = std::max(r.s, s);
  r.rate = (s - r.s) / dt;  // what the body drives at over the step
  r.halting = s >= stop && r.rate > 0.0;
  r.s = s;
  if (r.s >= end && r.arrival == 0.0) r.arrival = t1;
}

double OrderedExecutor::leastProfileTime(int i) const {
  const ProgressPath& path = graph_.path(i);
  const double accel = limits_.maxAccel > 0.0 ? kProfileShare * limits_.maxAccel : kInfinity;
  const double vmax = limits_.maxSpeed > 0.0 ? kProfileShare * limits_.maxSpeed : kInfinity;
  double total = 0.0, length = 0.0, fastest = 0.0;
  for (int m = 0; m < path.segments(); ++m) {
    length += path.start(m + 1) - path.start(m);
    fastest = std::max(fastest, std::min(vmax, path.speed(m) / dist_[i].factor));
    if (m + 1 < path.segments() && !turnsAt(path, m + 1)) continue;
    // From rest to rest over the run: accelerating to the top speed and back, or half way.
    const double v = std::min(fastest, std::sqrt(accel * length));
    total += length / v + v / accel;
    length = fastest = 0.0;
  }
  return total;
}

void OrderedExecutor::pushKnot(int i, double t, double s) {
  mergeKnot(knots_[i], graph_.path(i), t, s);
}

void OrderedExecutor::mergeKnot(KnotLog& log, const ProgressPath& p, double t, double s) {
  std::vector<Knot>& k = log.knots;
  if (!k.empty() && k.back().t >= t) {
    k.back().s = s;
    return;
  }
  if (k.size() >= 2) {
    const Knot& a = k[k.size() - 2];
    const Knot& b = k.back();
    // A robot standing still (most of them, most of the time) merges without a path lookup. A
    // knot on a vertex of the path stays, so that every piece keeps to one segment.
    if (a.s == b.s && b.s == s) {
      k.back() = {t, s};
      return;
    }
    if (!(p.segments() > 0 && p.start(p.segmentAt(b.s, log.hint)) == b.s)) {
      const double lo = std::max(log.lo, (b.s - kMergeTolerance - a.s) / (b.t - a.t));
      const double hi = std::min(log.hi, (b.s + kMergeTolerance - a.s) / (b.t - a.t));
      const double slope = (s - a.s) / (t - a.t);
      if (lo <= slope && slope <= hi) {
        k.back() = {t, s};
        log.lo = lo;
        log.hi = hi;
        return;
      }
    }
  }
  k.push_back({t, s});
  log.lo = -kInfinity;
  log.hi = kInfinity;
}

void OrderedExecutor::recordHold(int robot, int leader, double from, double to, double lost) {
  robots_[robot].held += lost;
  int& open = openHold_[robot];
  if (open >= 0 && holds_[open].waitsFor == leader && holds_[open].end >= from - 1e-12) {
    holds_[open].end = to;
    return;
  }
  open = static_cast<int>(holds_.size());
  holds_.push_back({robot, leader, from, to});
}

void OrderedExecutor::bindFollower(int j, double reach, const std::vector<double>& slack,
                                   bool cached) {
  auto slackOf = [&](int i) { return slack.empty() ? 0.0 : slack[i]; };
  const ProgressPath& p = graph_.path(j);
  const std::vector<Dependency>& deps = graph_.dependencies();
  const double s = robots_[j].s, freeEnd = freeEnd_[j];
  std::size_t hint = robots_[j].segmentHint;
  const int first = p.stretchOf(p.segmentAt(s, hint));
  const int last = p.stretchOf(p.segmentAt(std::max(reach, freeEnd), hint));
  double bound = kInfinity, lower = kInfinity;
  int by = -1;
  for (int k = first; k <= last; ++k) {
    for (int idx : graph_.following(j, k)) {
      const Dependency& d = deps[idx];
      if (!lagging_[d.leader]) continue;
      if (cached) {
        // Cheap first: a leader past its stretch binds nobody, and a dependency whose lowest
        // critical point lies beyond this step's motion cannot bind now (it counts for later).
        const ProgressPath& lp = graph_.path(d.leader);
        if (robots_[d.leader].s >= lp.start(lp.stretchVertex(d.leaderStretch + 1))) continue;
        double& low = minCritical_[idx];
        if (std::isnan(low)) low = graph_.criticalPoint(d, -kInfinity);
        if (low >= freeEnd) {
          lower = std::min(lower, low);
          continue;
        }
      }
      // A body off its reference may be anywhere within its slack of it.
      const double margin = slackOf(d.leader) + slackOf(j);
      const double leader = robots_[d.leader].s - slackOf(d.leader);
      double c = graph_.criticalPoint(d, leader, margin) - slackOf(j);
      // A robot the limit stops is let on to where the plan has it when the leader is there: so
      // a stopped robot is never earlier in the plan's time than its leader, and holds form no
      // cycle. (Only a plan passing within kOrderTolerance puts that beyond the limit.)
      if (c <= s) c = std::max(c, graph_.plannedFollower(d, leader) - slackOf(j));
      lower = std::min(lower, c);
      if (c < bound) {
        bound = c;
        by = d.leader;
      }
    }
  }
  bound_[j] = std::max(bound, s);
  boundBy_[j] = by;
  cacheValid_[j] = 1;
  cacheBound_[j] = lower;
  cacheEnd_[j] = last + 1 >= p.stretches() ? kInfinity : p.start(p.stretchVertex(last + 1));
}

void OrderedExecutor::step(double t0, double t1, const std::vector<double>& slack) {
  const int n = graph_.robots();
  const bool profile = limits_.active();
  freeEnd_.resize(n);
  bound_.resize(n);
  boundBy_.resize(n);
  lagging_.resize(n);
  onPiece_.resize(n);
  driving_.resize(n);
  free_.resize(n);
  freeKnots_.resize(n);
  auto slackOf = [&](int i) { return slack.empty() ? 0.0 : slack[i]; };
  const double accel = limits_.maxAccel > 0.0 ? kProfileShare * limits_.maxAccel : kInfinity;
  // Only leaders behind their schedule bound their followers; a robot they bind falls behind
  // in turn, and its followers are looked at again (a worklist, to the same fixed point as
  // passes over every robot). With every robot on its schedule nothing binds.
  const bool cached = slack.empty() && !profile;
  auto invalidateFollowers = [&](int i, bool enqueue) {
    for (int q = followerStart_[i]; q < followerStart_[i + 1]; ++q) {
      cacheValid_[followers_[q]] = 0;
      if (enqueue) queue_.push_back(followers_[q]);
    }
  };
  bool anyLagging = false;
  // Each robot's motion as if nothing held it; kept, since most robots are not held.
  for (int i = 0; i < n; ++i) {
    bound_[i] = kInfinity;
    boundBy_[i] = -1;
    // advanceOnPiece's first test, here so that most robots cost no call.
    const Robot& r = robots_[i];
    if (!profile && knotPending_[i] && t0 == lastTime_ && t1 < r.pieceUntil) {
      freeEnd_[i] = r.piece.at(t1);
      onPiece_[i] = 1;
    } else {
      onPiece_[i] = !profile && advanceOnPiece(i, robots_[i], t0, t1, freeEnd_[i]);
    }
    if (onPiece_[i]) {
      lagging_[i] = 0;
      driving_[i] = 0;
      if (lastLagging_[i]) invalidateFollowers(i, false);
      continue;
    }
    driving_[i] = !profile && advanceDriving(i, robots_[i], t0, t1, freeEnd_[i]);
    if (driving_[i]) {
      lagging_[i] = 1;
      anyLagging = true;
      if (!lastLagging_[i]) invalidateFollowers(i, false);
      continue;
    }
    free_[i] = robots_[i];
    freeKnots_[i].clear();
    bool wanted = false;
    if (profile) {
      advanceProfile(i, free_[i], t0, t1, kInfinity, slackOf(i), wanted);
      lagging_[i] = 1;
    } else {
      lagging_[i] = !advanceExact(i, free_[i], t0, t1, kInfinity, &freeKnots_[i], wanted);
    }
    freeEnd_[i] = free_[i].s;
    anyLagging = anyLagging || lagging_[i];
    if (lagging_[i] != lastLagging_[i]) invalidateFollowers(i, false);
  }
  auto reachOf = [&](int j) {
    // A profile must see a limit as far ahead as it needs to brake from the speed it may reach
    // in this step; a robot at rest that would start must see it too, or it creeps on.
    const double fastest = robots_[j].rate + accel * (t1 - t0);
    return profile ? std::max(freeEnd_[j],
                              robots_[j].s + fastest * (fastest / (2.0 * accel) + 2.0 * (t1 - t0)))
                   : freeEnd_[j];
  };
  auto moving = [&](int j) { return freeEnd_[j] > robots_[j].s && graph_.path(j).segments() > 0; };
  auto bind = [&](int j) {
    bindFollower(j, reachOf(j), slack, cached);
    if (bound_[j] < freeEnd_[j] && !lagging_[j]) {
      lagging_[j] = 1;
      invalidateFollowers(j, true);
    }
  };
  if (anyLagging) {
    queue_.clear();
    for (int j = 0; j < n; ++j) {
      if (!moving(j)) continue;
      // The limit found earlier still holds and lies beyond this step's motion.
      if (cached && cacheValid_[j] && freeEnd_[j] <= cacheBound_[j] && freeEnd_[j] < cacheEnd_[j])
        continue;
      bind(j);
    }
    while (!queue_.empty()) {
      const int j = queue_.back();
      queue_.pop_back();
      if (!cacheValid_[j] && moving(j)) bind(j);
    }
  }
  bool moved = false;
  done_ = true;
  for (int i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    const double before = r.s;
    lastLagging_[i] = lagging_[i];
    const bool bound = profile ? bound_[i] < kInfinity : bound_[i] < freeEnd_[i];
    if (onPiece_[i] && !bound) {
      // On one piece of its plan: the knot at the end of the step is pushed only when the robot
      // leaves the piece (or the run ends), since the knots in between would merge anyway.
      r.s = freeEnd_[i];
      knotPending_[i] = 1;
      openHold_[i] = -1;
    } else if (knotPending_[i]) {
      pushKnot(i, t0, before);
      knotPending_[i] = 0;
    }
    if (onPiece_[i] && !bound) {
      // Done above.
    } else if (driving_[i]) {
      // One straight piece (or none): as below, the state being the robot's own.
      r.s = bound ? bound_[i] : freeEnd_[i];
      pushKnot(i, t1, r.s);
      if (bound)
        recordHold(i, boundBy_[i], t0, t1,
                   (t1 - t0) * (1.0 - (r.s - before) / (freeEnd_[i] - before)));
      else
        openHold_[i] = -1;
    } else if (!bound) {
      r = free_[i];
      if (profile) pushKnot(i, t1, r.s);
      for (const Knot& k : freeKnots_[i]) pushKnot(i, k.t, k.s);
      openHold_[i] = -1;
    } else if (profile) {
      bool wanted = false;
      advanceProfile(i, r, t0, t1, bound_[i], slackOf(i), wanted);
      pushKnot(i, t1, r.s);
      recordHold(i, boundBy_[i], t0, t1,
                 (t1 - t0) * (1.0 - (r.s - before) / (freeEnd_[i] - before)));
    } else if (onPiece_[i] || freeKnots_[i].size() == 1) {
      // One straight piece: drive to the limit over the whole step rather than rush and wait, so
      // that a robot following a delayed leader moves smoothly behind it.
      if (!onPiece_[i]) r = free_[i];
      r.s = bound_[i];
      pushKnot(i, t1, r.s);
      recordHold(i, boundBy_[i], t0, t1,
                 (t1 - t0) * (1.0 - (r.s - before) / (freeEnd_[i] - before)));
    } else {
      std::vector<Knot> step;
      bool wanted = false;
      advanceExact(i, r, t0, t1, bound_[i], &step, wanted);
      for (const Knot& k : step) pushKnot(i, k.t, k.s);
      // Held from the moment it reached the limit.
      double from = t1;
      for (auto it = step.rbegin(); it != step.rend() && it->s == r.s; ++it) from = it->t;
      recordHold(i, boundBy_[i], from, t1, t1 - from);
    }
    if (r.s != before) {
      moved = true;
      position_[i] = graph_.path(i).position(r.s, positionHint_[i]);
    }
    done_ = done_ && reached(i) && r.rate == 0.0;
  }
  lastTime_ = t1;
  bool waiting = false;
  for (int i = 0; i < n && !moved && !waiting; ++i) {
    Robot& r = robots_[i];
    waiting = t1 < r.pausedUntil || (r.s < graph_.path(i).length() && !wantsToLeave(i, r, t1));
  }
  stuckFor_ = (moved || waiting || done_) ? 0.0 : stuckFor_ + (t1 - t0);
}

bool OrderedExecutor::reached(int robot) const {
  return robots_[robot].s >= graph_.path(robot).length();
}

std::vector<Trajectory> OrderedExecutor::executed() const {
  std::vector<Trajectory> out(graph_.robots());
  for (int i = 0; i < graph_.robots(); ++i) {
    // The knot at the end of the last step, which a robot on its plan has not pushed.
    KnotLog log = knots_[i];
    if (knotPending_[i]) mergeKnot(log, graph_.path(i), lastTime_, robots_[i].s);
    std::size_t at = 0;
    for (const Knot& k : log.knots)
      out[i].points.push_back({k.t, graph_.path(i).position(k.s, at)});
  }
  return out;
}

}  // namespace wfsim::sim

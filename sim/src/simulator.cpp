#include "wfsim/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <string>

#include "contact_log.hpp"
#include "ordered_executor.hpp"
#include "physics_world.hpp"
#include "reference.hpp"
#include "swept_check.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/faults.hpp"

namespace wfsim::sim {

namespace {

// Physical mode: a robot pushed off its reference catches up at most this many times its speed,
// so a released robot does not shoot through its neighbours.
constexpr double kCatchUpSpeedFactor = 2.0;
// A robot whose reference rests and which sits this close to it is parked (float positions
// cannot land closer than their rounding).
constexpr double kParkDistance = 1e-5;
// Plans reaching further than this are refused before float positions lose all precision.
constexpr double kMaxCoordinate = 1e6;

void checkOptions(const SimOptions& o) {
  if (!(o.hz > 0.0 && o.hz <= 1e6))
    throw InputError("--hz", "the step rate must be a number in (0, 1e6]");
  if (!(o.tolerance >= 0.0 && o.tolerance < 1.0))
    throw InputError("--tolerance", "the tolerance must be a number in [0, 1)");
}

// Box2D moves a body at most b2_maxTranslation (2 cells) a step: a faster command is clipped, and
// the body falls behind its reference.
constexpr double kMaxCellsPerStep = 2.0;

// A figure of a message, in the shortest %g form.
std::string figure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void checkStepRate(const Scenario& s, const SimOptions& o) {
  // A physical body catches up at up to kCatchUpSpeedFactor times its speed.
  const double factor = o.mode == Mode::kPhysical ? kCatchUpSpeedFactor : 1.0;
  for (const Agent& a : s.agents) {
    const double cells = a.speed * factor / o.hz;
    if (!(cells > kMaxCellsPerStep)) continue;
    throw InputError("--hz",
                     "at " + figure(o.hz) + " Hz agent '" + a.name + "' (speed " + figure(a.speed) +
                         ") may move " + figure(cells) + " cells a step, more than the " +
                         figure(kMaxCellsPerStep) + " Box2D moves a body; use --hz " +
                         figure(std::ceil(a.speed * factor / kMaxCellsPerStep)) + " or more");
  }
}

void checkSchedule(const Scenario& s, const Plan& plan) {
  if (plan.schedule.size() != s.agents.size()) {
    throw InputError("plan", "the schedule has " + std::to_string(plan.schedule.size()) +
                                 " agents, the scenario " + std::to_string(s.agents.size()));
  }
  for (const AgentPlan& a : plan.schedule) {
    const auto& pts = a.trajectory.points;
    if (pts.empty()) throw InputError("plan", "agent '" + a.name + "' has no waypoints");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Waypoint& w = pts[i];
      if (!(std::abs(w.t) <= kMaxCoordinate && std::abs(w.p.x()) <= kMaxCoordinate &&
            std::abs(w.p.y()) <= kMaxCoordinate)) {
        throw InputError(
            "plan", "agent '" + a.name + "': waypoint " + std::to_string(i) + " is out of range");
      }
      if (i > 0 && w.t < pts[i - 1].t) {
        throw InputError("plan",
                         "agent '" + a.name + "': time goes back at waypoint " + std::to_string(i));
      }
    }
  }
}

Vec2 clampedNorm(const Vec2& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec2(v * (limit / n)) : v;
}

// Physical mode with --max-accel: the share of the acceleration limit a body spends closing its
// error to the reference; the ordered reference itself uses at most 0.75 of it.
constexpr double kCorrectionShare = 0.2;

// A drive with bounded acceleration cannot land dead-beat on its reference: that overshoots and
// then oscillates without end. It follows the reference's velocity over the step (from `from` to
// `to`) and closes its error no faster than it can brake to a stop on the reference, so it never
// passes its reference.
Vec2 trackingVelocity(const Vec2& to, const Vec2& from, const Vec2& body, double dt,
                      const SimOptions& o) {
  const Vec2 error = from - body;
  const double e = error.norm();
  const double closing = std::min(e / dt, std::sqrt(2.0 * kCorrectionShare * o.maxAccel * e));
  return (to - from) / dt + (e > 0.0 ? Vec2(error * (closing / e)) : Vec2::Zero());
}

std::vector<RobotDisturbance> disturbancesOf(const Plan& plan, const SimOptions& o) {
  const int n = static_cast<int>(plan.schedule.size());
  std::vector<RobotDisturbance> out(n);
  if (o.slowdown) {
    const std::vector<bool> slowed = drawSlowdown(n, *o.slowdown);
    for (int i = 0; i < n; ++i) out[i].factor = slowed[i] ? o.slowdown->factor : 1.0;
  }
  if (o.stalls) {
    auto stalls = drawStalls(plan, *o.stalls);
    for (int i = 0; i < n; ++i) out[i].stalls = std::move(stalls[i]);
  }
  for (const Delay& d : o.delays) {
    checkDelay(d, n);
    out[d.agent].delays.push_back(d);
  }
  return out;
}

double horizonOf(const Plan& plan) {
  double horizon = 0.0;
  for (const AgentPlan& a : plan.schedule) horizon = std::max(horizon, a.trajectory.endTime());
  return horizon;
}

// The steps a run lasting `horizon` seconds needs; throws InputError naming the step limit when
// they are more than it allows.
long long stepsNeeded(double horizon, const SimOptions& o) {
  // Compared as a double first: a delay of 1e17 s would overflow the integer step count.
  const double needed = std::ceil(horizon * o.hz - 1e-9);
  const long long steps =
      needed < 9e18 ? static_cast<long long>(needed) : std::numeric_limits<long long>::max() - 1;
  if (!(needed + 1 <= static_cast<double>(o.maxSteps))) {
    throw InputError("plan", "lasting " + std::to_string(horizon) + " s it needs " +
                                 std::to_string(steps) + " steps, more than the limit of " +
                                 std::to_string(o.maxSteps) +
                                 " (lower --hz, or raise --max-steps)");
  }
  return steps;
}

void checkExecution(const SimOptions& o) {
  for (const auto& [value, flag] :
       {std::pair{o.maxAccel, "--max-accel"}, {o.maxSpeed, "--max-speed"}}) {
    if (!(value >= 0.0 && std::isfinite(value)))
      throw InputError(flag, "the limit must be a finite number > 0");
    if (value > 0.0 && o.mode != Mode::kPhysical)
      throw InputError(flag, "limits a body's dynamics, so it needs --mode physical");
  }
}

}  // namespace

void checkSimOptions(const SimOptions& options) {
  checkOptions(options);
  checkExecution(options);
}

SimResult simulate(const Scenario& scenario, const Plan& plan, const SimOptions& options) {
  checkSimOptions(options);
  checkStepRate(scenario, options);
  checkSchedule(scenario, plan);
  const auto clockStart = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const int n = static_cast<int>(scenario.agents.size());
  const bool ordered = options.execution == Execution::kOrdered;
  const double dt = 1.0 / options.hz;
  SimResult result;

  // Timed: the schedule with its faults applied, played against the clock.
  Plan executed;
  long long steps = 0;
  std::vector<ReferenceCursor> refs;
  // Ordered: the dependency graph and the executor that applies the faults online.
  std::optional<DependencyGraph> graph;
  std::optional<OrderedExecutor> executor;
  std::vector<Vec2> prev(n), cur(n), target(n), velocity(n, Vec2::Zero());
  std::vector<double> slack;
  if (ordered) {
    // A robot never runs ahead of its own schedule with its faults, so the run lasts at least as
    // long as the timed one (and as its reference takes to drive within the limits): refused up
    // front as there.
    double horizon = horizonOf(applyFaults(plan, options));
    stepsNeeded(horizon, options);
    graph.emplace(scenario, plan);
    result.dependencies = static_cast<long long>(graph->dependencies().size());
    result.graphBuildTime = graph->buildSeconds();
    const Limits limits{options.maxAccel, options.maxSpeed};
    executor.emplace(*graph, disturbancesOf(plan, options), limits);
    if (limits.active()) {
      for (int i = 0; i < n; ++i) horizon = std::max(horizon, executor->leastProfileTime(i));
      stepsNeeded(horizon, options);
    }
    for (int i = 0; i < n; ++i) prev[i] = target[i] = executor->position(i);
    if (options.mode == Mode::kPhysical) slack.assign(n, 0.0);
  } else {
    executed = applyFaults(plan, options);
    steps = stepsNeeded(horizonOf(executed), options);
    for (int i = 0; i < n; ++i) {
      refs.emplace_back(executed.schedule[i].trajectory);
      prev[i] = target[i] = refs[i].at(0.0);
    }
  }
  PhysicsWorld world(scenario, prev, options.mode);
  ContactLog log;
  SweptCheck swept(scenario, world.boxes(), options.tolerance);
  std::vector<PairSample> samples;

  // Box2D pairs shapes at the first step; a zero-length step samples the start.
  world.step(0.0);
  for (int i = 0; i < n; ++i) cur[i] = world.position(i);
  long long k = 0;
  for (;; ++k) {
    const double t = static_cast<double>(k) / options.hz;
    // A pair in which nothing moved keeps its depth; only an open contact needs it again.
    auto moved = [&](int i) { return k == 0 || prev[i] != cur[i]; };
    world.samplePairs(samples, [&](int a, int b, int box) {
      return moved(a) || (b >= 0 && moved(b)) || log.active(pairKey(a, b, box));
    });
    for (const PairSample& s : samples) {
      const std::uint64_t key = pairKey(s.a, s.b, s.box);
      const bool deeper = s.depth > options.tolerance;
      if (k > 0) swept.check(s, prev, cur, log.active(key) || deeper, t - dt, result);
      if (!deeper) continue;
      ContactRecord r;
      r.a = s.a;
      r.b = s.b;
      r.position = s.point;
      r.maxDepth = s.depth;
      if (s.b < 0) r.wallCell = nearestCell(world.boxes()[s.box], cur[s.a]);
      log.observe(key, t, r);
    }
    log.endSample();
    if (ordered ? executor->done() || executor->stuck() || k + 1 >= options.maxSteps : k == steps)
      break;

    const double next = static_cast<double>(k + 1) / options.hz;
    if (ordered) {
      // A body within its float rounding of its reference is on it: counted as slack, a
      // leader resting at its goal would hold a follower that passes it at touching distance.
      for (int i = 0; i < static_cast<int>(slack.size()); ++i)
        slack[i] = std::max(0.0, (cur[i] - target[i]).norm() - kParkDistance);
      executor->step(t, next, slack);
    }
    for (int i = 0; i < n; ++i) {
      const Vec2 goal = ordered ? executor->position(i) : refs[i].at(next);
      const bool resting = goal == target[i] && (goal - cur[i]).norm() < kParkDistance;
      if (resting) {
        target[i] = goal;
        world.park(i);
        velocity[i] = Vec2::Zero();
        continue;
      }
      // Dead-beat: the velocity that lands the body on its reference at the end of the step.
      Vec2 v = (goal - cur[i]) / dt;
      if (options.mode == Mode::kPhysical) {
        if (options.maxAccel > 0.0) v = trackingVelocity(goal, target[i], cur[i], dt, options);
        v = clampedNorm(v, kCatchUpSpeedFactor * scenario.agents[i].speed);
        // A real drive: its acceleration and speed are bounded, so the body lags.
        if (options.maxAccel > 0.0)
          v = velocity[i] + clampedNorm(v - velocity[i], options.maxAccel * dt);
        if (options.maxSpeed > 0.0) v = clampedNorm(v, options.maxSpeed);
      }
      target[i] = goal;
      velocity[i] = v;
      world.setVelocity(i, v);
    }
    world.step(dt);
    prev.swap(cur);
    for (int i = 0; i < n; ++i) {
      cur[i] = world.position(i);
      result.maxTrackingError = std::max(result.maxTrackingError, (cur[i] - target[i]).norm());
    }
  }

  result.contacts = log.finish();
  for (const ContactRecord& c : result.contacts)
    ++(c.b >= 0 ? result.robotContacts : result.wallContacts);
  result.steps = k;
  result.simulatedTime = static_cast<double>(k) / options.hz;
  result.wallTime = std::max(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count(), 1e-9);
  result.cpuTime = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  result.realTimeFactor = result.simulatedTime / result.wallTime;
  result.mode = options.mode;
  result.hz = options.hz;
  result.tolerance = options.tolerance;
  result.delays = options.delays;
  result.slowdown = options.slowdown;
  result.stalls = options.stalls;
  result.execution = options.execution;
  result.maxAccel = options.maxAccel;
  result.maxSpeed = options.maxSpeed;
  result.scenarioDigest = resultDigest(scenario);
  result.planDigest = resultDigest(plan);
  result.plannedFlowtime = flowtimeOf(plan);
  result.plannedMakespan = makespanOf(plan);
  result.agents.resize(n);
  if (ordered) {
    result.executed = executor->executed();
    if (!executor->done())
      result.unfinished = executor->stuck() ? Unfinished::kStuck : Unfinished::kStepLimit;
  }
  for (int i = 0; i < n; ++i) {
    AgentOutcome& a = result.agents[i];
    a.plannedArrival = plan.schedule[i].trajectory.arrivalTime();
    if (ordered) {
      a.reached = executor->reached(i);
      // Short of its goal: when it came to rest, as its executed motion says.
      a.arrival = a.reached ? executor->arrival(i) : result.executed[i].arrivalTime();
      a.held = executor->heldTime(i);
    } else {
      a.arrival = executed.schedule[i].trajectory.arrivalTime();
    }
    result.allReached = result.allReached && a.reached;
    result.executedFlowtime += a.arrival;
    result.executedMakespan = std::max(result.executedMakespan, a.arrival);
    result.heldTime += a.held;
  }
  if (ordered) result.holds = executor->holds();
  return result;
}

std::string unfinishedMessage(const SimResult& r, long long maxSteps) {
  int short_ = 0;
  for (const AgentOutcome& a : r.agents) short_ += a.reached ? 0 : 1;
  const std::string left = std::to_string(short_) + " of " + std::to_string(r.agents.size()) +
                           " robots short of their goals";
  if (r.unfinished == Unfinished::kStepLimit)
    return "the run did not finish: it reached the step limit of " + std::to_string(maxSteps) +
           " (--max-steps) at t = " + figure(r.simulatedTime) + " s with " + left;
  return "the run did not finish: no robot moved for " + figure(OrderedExecutor::kStuckSeconds) +
         " s of simulated time (the holds deadlocked) at t = " + figure(r.simulatedTime) +
         " s with " + left;
}

Plan executedReference(const Plan& plan, const SimResult& result) {
  if (!result.executed.empty()) {
    Plan out = plan;
    for (std::size_t i = 0; i < out.schedule.size() && i < result.executed.size(); ++i)
      out.schedule[i].trajectory = result.executed[i];
    return out;
  }
  SimOptions faults;
  faults.delays = result.delays;
  faults.slowdown = result.slowdown;
  faults.stalls = result.stalls;
  return applyFaults(plan, faults);
}

std::string summaryLine(const SimResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %d contacts (%d robot-robot, %d robot-wall), %lld steps at %g Hz, "
                "simulated %.3f s in %.3f s wall, %.3f s cpu (real-time factor %.1f), max "
                "tracking error %.3g, %d swept-test disagreements",
                modeName(r.mode).c_str(), r.robotContacts + r.wallContacts, r.robotContacts,
                r.wallContacts, r.steps, r.hz, r.simulatedTime, r.wallTime, r.cpuTime,
                r.realTimeFactor, r.maxTrackingError, r.disagreements);
  std::string line = buf;
  if (r.execution == Execution::kOrdered) {
    int reached = 0;
    for (const AgentOutcome& a : r.agents) reached += a.reached ? 1 : 0;
    std::snprintf(buf, sizeof buf,
                  "; ordered: %lld dependencies built in %.2f ms, held %.3f s in total, flowtime "
                  "%.6g executed / %.6g planned, makespan %.6g / %.6g, %d of %zu robots reached "
                  "their goals",
                  r.dependencies, r.graphBuildTime * 1e3, r.heldTime, r.executedFlowtime,
                  r.plannedFlowtime, r.executedMakespan, r.plannedMakespan, reached,
                  r.agents.size());
    line += buf;
  }
  return line;
}

}  // namespace wfsim::sim

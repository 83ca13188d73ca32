// C-Repair, AA-Repair and the naive sequential planner (Andreychuk & Yakovlev, IJCAI-18): every
// agent follows its egocentric path; only the waits along it are chosen, agent by agent.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <sstream>
#include <thread>

#include "fallback.hpp"
#include "planners.hpp"
#include "wait_adjust.hpp"
#include "wfsim/grid_search.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {

namespace {

struct EgocentricPaths {
  std::vector<std::vector<Cell>> paths;  // by scenario index
  std::string failure;                   // empty when every agent has a path
};

// Paths that ignore the other agents' motion but treat their starts and goals as blocked. The
// searches are independent, so `threads` run them side by side (agent i on thread i % threads),
// each with its own search and mask: the paths are those of one thread.
EgocentricPaths egocentricPaths(const Scenario& s, bool anyAngle, int threads,
                                const Deadline& deadline, SearchRule rule = SearchRule::kWfsim) {
  const std::size_t n = s.agents.size();
  std::vector<std::vector<Cell>> paths(n);
  std::vector<std::uint8_t> searched(n, 0);
  // The other agents rest at these endpoints as discs: a path may pass them touching.
  double occupantRadius = 0.0;
  for (const Agent& a : s.agents) occupantRadius = std::max(occupantRadius, a.radius);
  std::atomic<bool> stop{false};
  auto work = [&](std::size_t first, std::size_t step) {
    GridSearch search(s.map);
    std::vector<std::uint8_t> mask = endpointMask(s, -1);
    for (std::size_t i = first; i < n && !stop; i += step) {
      const Agent& a = s.agents[i];
      mask[s.map.index(a.start)] = 0;
      mask[s.map.index(a.goal)] = 0;
      paths[i] = anyAngle ? search.thetaStar(a.start, a.goal, a.radius, &mask, occupantRadius, rule)
                          : search.aStar(a.start, a.goal, &mask, rule);
      mask[s.map.index(a.start)] = 1;
      mask[s.map.index(a.goal)] = 1;
      searched[i] = 1;
      if (paths[i].empty() || deadline.passed()) stop = true;
    }
  };
  const std::size_t step = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(n, 1));
  {
    std::vector<std::jthread> helpers;
    for (std::size_t k = 1; k < step; ++k) helpers.emplace_back(work, k, step);
    work(0, step);
  }
  EgocentricPaths out;
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = s.agents[i];
    if (!searched[i] || !paths[i].empty()) continue;
    const WellFormedReport wfi = checkWellFormed(s);
    out.failure = "agent '" + a.name + "' has no path from " + toString(a.start) + " to " +
                  toString(a.goal) + " that avoids the other agents' endpoints" +
                  (wfi.wellFormed ? "" : " (not well-formed: " + wfi.problem + ")");
    return out;
  }
  if (deadline.passed()) {  // which also left agents unsearched
    out.failure = "time limit hit during the egocentric searches";
    return out;
  }
  out.paths = std::move(paths);
  return out;
}

double moveDuration(const std::vector<Cell>& path, std::size_t k, double speed) {
  return (centerOf(path[k + 1]) - centerOf(path[k])).norm() / speed;
}

// Builds the timed trajectory from arrival and departure times at each path cell.
Trajectory timedTrajectory(const std::vector<Cell>& path, const std::vector<double>& arrive,
                           const std::vector<double>& depart) {
  Trajectory tr;
  tr.points.reserve(2 * path.size());
  for (std::size_t k = 0; k < path.size(); ++k) {
    tr.points.push_back({arrive[k], centerOf(path[k])});
    if (k + 1 < path.size() && depart[k] > arrive[k])
      tr.points.push_back({depart[k], centerOf(path[k])});
  }
  return tr;
}

// At most one move and one wait per path cell, and the final rest: a bound on the pieces the
// trajectories file in the motion index.
std::size_t pieceBound(const std::vector<std::vector<Cell>>& paths) {
  std::size_t pieces = 0;
  for (const std::vector<Cell>& path : paths) pieces += 2 * path.size() + 1;
  return pieces;
}

constexpr double kTimeEps = 1e-9;

// The index of the safe interval holding t, or -1. The intervals are sorted and disjoint, so the
// first whose end reaches t is the only one that can hold it.
int intervalHolding(const std::vector<Interval>& safe, double t) {
  const auto it = std::lower_bound(safe.begin(), safe.end(), t, [](const Interval& iv, double x) {
    return iv.hi + kTimeEps < x;
  });
  if (it == safe.end() || t < it->lo - kTimeEps) return -1;
  return static_cast<int>(it - safe.begin());
}

struct RepairCounts {
  long long waitSteps = 0;        // delta increments of the waits
  long long waitAdjustments = 0;  // segments whose wait had to be raised
  long long backwardShifts = 0;
  long long waitsMovedBack = 0;  // waits moved towards the start once the timing was found
};

// Prioritized wait adjustment of one agent's path against the fixed trajectories in `index`.
class WaitAdjuster {
 public:
  // The agent stands at path[0] from time `start` (0 for a one-shot plan) on. One adjuster serves
  // every agent of a plan in turn, so that its buffers are allocated once.
  WaitAdjuster(const MotionIndex& index, double delta, double horizon, double start = 0.0)
      : index_(index), delta_(delta), horizon_(horizon), start_(start), move_(index) {}

  // No move can be blocked past the time the fixed agents have all come to rest.
  void setHorizon(double horizon) { horizon_ = horizon; }

  // Returns false with `failure` set when no timing exists (never on a well-formed instance).
  bool adjust(const Agent& agent, const std::vector<Cell>& path, Trajectory& out,
              RepairCounts& counts, std::string& failure) {
    const std::size_t m = path.size() - 1;
    std::vector<double>& arrive = arrive_;
    std::vector<double>& depart = depart_;
    std::vector<double>& minDepart = minDepart_;
    std::vector<double>& duration = duration_;
    arrive.assign(m + 1, start_);
    depart.assign(m + 1, start_);
    minDepart.assign(m + 1, start_);
    duration.assign(m, 0.0);
    for (std::size_t k = 0; k < m; ++k) duration[k] = moveDuration(path, k, agent.speed);
    if (safe_.size() < m + 1) safe_.resize(m + 1);
    known_.assign(m + 1, 0);
    auto safeAt = [&](std::size_t k) -> const std::vector<Interval>& {
      if (!known_[k]) {
        safe_[k].clear();
        appendSafeIntervals(index_, centerOf(path[k]), agent.radius, start_, safe_[k], &scratch_);
        known_[k] = 1;
      }
      return safe_[k];
    };
    // Shifts the arrival at cell k into the safe interval `target` by delaying cell k - 1.
    auto shiftBack = [&](std::size_t& k, const Interval& target) {
      ++counts.backwardShifts;
      if (k == 0) return false;
      --k;
      minDepart[k] = std::max(minDepart[k], target.lo - duration[k]);
      return true;
    };
    std::size_t k = 0;
    long long iterations = 0;
    while (true) {
      if (++iterations > 2'000'000) {
        failure = "agent '" + agent.name + "': wait adjustment did not converge";
        return false;
      }
      if (k == m) {
        // The goal: the agent rests there forever, so it must arrive in the last, endless interval.
        const std::vector<Interval>& safe = safeAt(k);
        const int arrivedIn = intervalHolding(safe, arrive[k]);
        if (arrivedIn >= 0 && std::isinf(safe[arrivedIn].hi)) break;
        if (safe.empty() || !std::isinf(safe.back().hi) || !shiftBack(k, safe.back())) {
          failure = "agent '" + agent.name + "' can never rest at its goal " + toString(path[m]);
          return false;
        }
        continue;
      }
      // Raise the wait at c_k in steps of delta until the move to c_k+1 is free.
      const double base = std::max(arrive[k], minDepart[k]);
      if (base <= arrive[k]) {
        // No wait wanted here: a straight run of cells ahead, free as one move, is free cell by
        // cell too (the same motion), so one query serves it.
        const std::size_t j = freeStraightRun(agent, path, duration, minDepart, k, base);
        if (j > k + 1) {
          for (; k < j; ++k) {
            depart[k] = arrive[k];
            arrive[k + 1] = arrive[k] + duration[k];
          }
          continue;
        }
      }
      double leave = base;
      long long steps = 0;
      // A move that is not free at once is asked again (the first free departure, the check of
      // the departure rounded to the grid): one walk of the buckets serves all three.
      move_.setMove(centerOf(path[k]), centerOf(path[k + 1]), duration[k], agent.radius);
      bool blocked = move_.collides(leave);
      while (blocked) {
        // Jump to the first free departure, then round up to the delta grid; the result is the
        // same as stepping by delta, without testing every step.
        const auto freeAt = move_.earliestDeparture(leave, horizon_);
        if (!freeAt) {
          failure = "agent '" + agent.name + "': the move " + toString(path[k]) + " -> " +
                    toString(path[k + 1]) + " is blocked forever";
          return false;
        }
        const long long next = static_cast<long long>(std::ceil((*freeAt - base) / delta_ - 1e-9));
        steps = std::max(steps + 1, next);
        leave = base + steps * delta_;
        blocked = move_.collides(leave);
      }
      if (steps > 0) {
        ++counts.waitAdjustments;
        counts.waitSteps += steps;
      }
      // The wait from arrival to departure must stay within one safe interval of c_k. Without a
      // wait nothing is to check: the free move that arrived here ends where this one starts.
      if (leave <= arrive[k]) {
        depart[k] = leave;
        arrive[k + 1] = leave + duration[k];
        ++k;
        continue;
      }
      const std::vector<Interval>& safe = safeAt(k);
      const int arrivedIn = intervalHolding(safe, arrive[k]);
      const int leaveIn = intervalHolding(safe, leave);
      if (arrivedIn >= 0 && leaveIn == arrivedIn) {
        depart[k] = leave;
        arrive[k + 1] = leave + duration[k];
        ++k;
        continue;
      }
      // Arrive later: in the interval holding the departure, or the next one after it.
      int target = leaveIn;
      if (target < 0) {
        for (std::size_t i = 0; i < safe.size(); ++i) {
          if (safe[i].lo > leave) {
            target = static_cast<int>(i);
            break;
          }
        }
      }
      if (target < 0 || !shiftBack(k, safe[target])) {
        failure = "agent '" + agent.name + "': backward shift ran past the start at " +
                  toString(path[0]) + " (the start is not safe to wait at)";
        return false;
      }
    }
    shiftWaitsBack(agent, path, duration, arrive, depart, safeAt, counts);
    out = timedTrajectory(path, arrive, depart);
    return true;
  }

 private:
  // The last cell j of the straight run of cells from c_k that the agent can follow departing at
  // t without a wait (no lower bound on a departure inside it is hit) and without a collision;
  // k when there is no such run of two moves or more.
  std::size_t freeStraightRun(const Agent& agent, const std::vector<Cell>& path,
                              const std::vector<double>& duration,
                              const std::vector<double>& minDepart, std::size_t k, double t) {
    const std::size_t m = path.size() - 1;
    const int dx = path[k + 1].x - path[k].x, dy = path[k + 1].y - path[k].y;
    std::size_t j = k + 1;
    double end = t + duration[k];
    while (j < m && path[j + 1].x - path[j].x == dx && path[j + 1].y - path[j].y == dy &&
           minDepart[j] <= end) {
      end += duration[j];
      ++j;
    }
    if (j < k + 2) return k;
    if (moveCollides(index_, centerOf(path[k]), centerOf(path[j]), t, end - t, agent.radius))
      return k;
    return j;
  }

  // Moves each wait at an inner cell c_k as far back towards the start as the motion from there
  // to c_k, delayed by the wait, stays free: the arrival is unchanged, and a wait at the start
  // is in nobody's way (every path avoids the starts), while a wait in the open blocks that cell
  // for every later agent.
  template <class SafeAt>
  void shiftWaitsBack(const Agent& agent, const std::vector<Cell>& path,
                      const std::vector<double>& duration, std::vector<double>& arrive,
                      std::vector<double>& depart, SafeAt& safeAt, RepairCounts& counts) {
    const std::size_t m = path.size() - 1;
    auto within = [&](std::size_t i, double lo, double hi) {
      const std::vector<Interval>& safe = safeAt(i);
      const int in = intervalHolding(safe, lo);
      return in >= 0 && in == intervalHolding(safe, hi);
    };
    for (std::size_t k = 1; k < m; ++k) {
      const double w = depart[k] - arrive[k];
      if (w <= kTimeEps) continue;
      // Back from c_k while the delayed moves are free and the delayed waits on the way stay
      // safe (a cell passed without a wait needs no check of its own: the free moves into and
      // out of it meet there).
      std::size_t lowest = k;
      while (lowest > 0) {
        const std::size_t j = lowest - 1;
        if (moveCollides(index_, centerOf(path[j]), centerOf(path[j + 1]), depart[j] + w,
                         duration[j], agent.radius))
          break;
        lowest = j;
        if (j > 0 && depart[j] > arrive[j] && !within(j, arrive[j] + w, depart[j] + w)) break;
      }
      // The furthest cell back whose own wait, made longer by w, stays within a safe interval.
      std::size_t to = k;
      for (std::size_t j = lowest; j < k; ++j) {
        if (within(j, arrive[j], depart[j] + w)) {
          to = j;
          break;
        }
      }
      if (to < k) ++counts.waitsMovedBack;
      for (std::size_t i = to; i < k; ++i) {
        depart[i] += w;
        arrive[i + 1] += w;
      }
    }
  }

  const MotionIndex& index_;
  double delta_;
  double horizon_;
  double start_;
  // Per path cell: the times and the safe intervals (computed when first needed); reused.
  std::vector<double> arrive_, depart_, minDepart_, duration_;
  std::vector<std::vector<Interval>> safe_;
  std::vector<std::uint8_t> known_;
  std::vector<Interval> scratch_;  // the index queries' buffer
  MoveQueries move_;               // the queries about the move whose wait is being raised
};

class RepairPlanner : public Planner {
 public:
  explicit RepairPlanner(bool anyAngle) : anyAngle_(anyAngle) {}
  std::string name() const override { return anyAngle_ ? "aa-repair" : "c-repair"; }
  bool anyAngle() const override { return anyAngle_; }
  std::vector<ParamSpec> parameters() const override {
    return {realParam("delta", 0.1, 0.0, kInfinity, "Wait increment (seconds)", true), orderParam(),
            integerParam("threads", 1, 1, 64,
                         "Threads for the egocentric searches (the plan is the same for any)"),
            realParam("fallback", 0, 0, 1e9,
                      "K > 0: an agent arriving later than K times its path's travel time is "
                      "planned by SIPP instead if that arrives earlier (not in the paper; 0 off)"),
            choiceParam("search", {"wfsim", "authors"}, 0,
                        anyAngle_ ? "Egocentric search: Lazy Theta*, or Theta* with the queue, tie "
                                    "and line-of-sight rules of the authors' AA-Repair (their "
                                    "paths exactly)"
                                  : "Egocentric search: A* with ties towards the start-goal line, "
                                    "or with the queue and tie rules of the authors' C-Repair "
                                    "(their paths exactly)")};
  }

  PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                      const Deadline& deadline) override {
    const std::vector<int> order =
        priorityOrder(scenario, params.choice<PriorityOrder>("order"), params.seed);
    const double delta = params.real("delta");
    const SearchRule rule = params.choice<SearchRule>("search");
    const EgocentricPaths ego = egocentricPaths(
        scenario, anyAngle_, static_cast<int>(params.integer("threads")), deadline, rule);
    const double searchTime = deadline.elapsed();
    if (!ego.failure.empty()) {
      return failure(deadline.passed() ? StatusKind::kTimeLimit : StatusKind::kFailed, ego.failure);
    }
    MotionIndex index(scenario.map.width(), scenario.map.height());
    index.reserve(pieceBound(ego.paths));
    Plan plan;
    plan.schedule.resize(scenario.agents.size());
    RepairCounts total;
    WaitAdjuster adjuster(index, delta, 0.0);
    double lastMotion = 0.0;
    double pathLengthSum = 0.0;
    std::optional<RepairFallback> fallback;
    if (params.real("fallback") > 0)
      fallback.emplace(scenario, index, anyAngle_, params.real("fallback"));
    for (int i : order) {
      const Agent& agent = scenario.agents[i];
      const std::vector<Cell>& path = ego.paths[i];
      Trajectory tr;
      RepairCounts counts;
      std::string failure;
      if (path.size() == 1) {
        tr.points.push_back({0.0, centerOf(path[0])});
      } else {
        adjuster.setHorizon(lastMotion + 1.0);
        if (!adjuster.adjust(agent, path, tr, counts, failure)) {
          return wfsim::failure(StatusKind::kFailed, failure);
        }
      }
      if (fallback) fallback->apply(i, path, tr, deadline);
      if (deadline.passed()) return wfsim::failure(StatusKind::kTimeLimit, "time limit hit");
      tr.simplify();  // fewer, longer pieces: a smaller index and a smaller plan
      lastMotion = std::max(lastMotion, tr.endTime());
      index.add(i, tr, agent.radius);
      pathLengthSum += pathLength(path);
      AgentPlan& ap = plan.schedule[i];
      ap.name = agent.name;
      ap.trajectory = std::move(tr);
      ap.stats.set("wait_adjustments", counts.waitAdjustments);
      ap.stats.set("wait_steps", counts.waitSteps);
      ap.stats.set("backward_shifts", counts.backwardShifts);
      ap.stats.set("waits_moved_back", counts.waitsMovedBack);
      total.waitAdjustments += counts.waitAdjustments;
      total.waitSteps += counts.waitSteps;
      total.backwardShifts += counts.backwardShifts;
      total.waitsMovedBack += counts.waitsMovedBack;
    }
    plan.stats.set("search_time", searchTime);
    plan.stats.set("repair_time", deadline.elapsed() - searchTime);
    plan.stats.set("wait_adjustments", total.waitAdjustments);
    plan.stats.set("wait_steps", total.waitSteps);
    plan.stats.set("backward_shifts", total.backwardShifts);
    plan.stats.set("waits_moved_back", total.waitsMovedBack);
    plan.stats.set("path_length", pathLengthSum);
    if (fallback) fallback->record(plan);
    return {{StatusKind::kSolved, ""}, std::move(plan)};
  }

 private:
  bool anyAngle_;
};

// Agent k waits until agents 1..k-1 have each followed their egocentric path in turn.
class NaivePlanner : public Planner {
 public:
  std::string name() const override { return "naive"; }
  std::vector<ParamSpec> parameters() const override { return {orderParam()}; }

  PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                      const Deadline& deadline) override {
    const std::vector<int> order =
        priorityOrder(scenario, params.choice<PriorityOrder>("order"), params.seed);
    const EgocentricPaths ego = egocentricPaths(scenario, false, 1, deadline);
    if (!ego.failure.empty()) {
      return failure(deadline.passed() ? StatusKind::kTimeLimit : StatusKind::kFailed, ego.failure);
    }
    Plan plan;
    plan.schedule.resize(scenario.agents.size());
    double clock = 0.0;
    for (int i : order) {
      const Agent& agent = scenario.agents[i];
      const std::vector<Cell>& path = ego.paths[i];
      std::vector<double> arrive(path.size(), clock), depart(path.size(), clock);
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        arrive[k + 1] = depart[k] + moveDuration(path, k, agent.speed);
        depart[k + 1] = arrive[k + 1];
      }
      arrive[0] = 0.0;  // waits at its start from t = 0 until its turn
      plan.schedule[i] = {agent.name, timedTrajectory(path, arrive, depart), {}};
      clock = arrive.back();
    }
    return {{StatusKind::kSolved, ""}, std::move(plan)};
  }
};

}  // namespace

bool waitAdjustPath(const MotionIndex& index, const Agent& agent, const std::vector<Cell>& path,
                    double startTime, double delta, double horizon, Trajectory& out,
                    std::string& failure) {
  if (path.size() == 1) {
    out.points.assign(1, {startTime, centerOf(path[0])});
    return true;
  }
  RepairCounts counts;
  WaitAdjuster adjuster(index, delta, horizon, startTime);
  return adjuster.adjust(agent, path, out, counts, failure);
}

std::unique_ptr<Planner> makeRepairPlanner(bool anyAngle) {
  return std::make_unique<RepairPlanner>(anyAngle);
}
std::unique_ptr<Planner> makeNaivePlanner() {
  return std::make_unique<NaivePlanner>();
}

}  // namespace wfsim

// Token Passing (Ma, Li, Kumar, Koenig, AAMAS 2017) in continuous time. Every robot's current
// trajectory is fixed in one spatial index; a free robot takes the released, unassigned task with
// the nearest pickup whose pickup and delivery are not where another robot's trajectory ends, and
// is planned alone through pickup and delivery against all the others. A robot without such a
// task leaves a task endpoint that a waiting task needs for a free parking endpoint, and
// otherwise rests; a resting robot is a trajectory that ends where it stands.

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <numeric>
#include <queue>

#include "engines.hpp"
#include "single_robot.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim::lifelong {

namespace {

constexpr int kDx[4] = {1, -1, 0, 0};
constexpr int kDy[4] = {0, 0, 1, -1};

// 4-connected step counts from cells of the map, each table computed once when first asked.
class Distances {
 public:
  explicit Distances(const GridMap& map) : map_(map) {}

  int between(Cell from, Cell to) {
    auto it = tables_.find(map_.index(from));
    if (it == tables_.end()) it = tables_.emplace(map_.index(from), bfs(from)).first;
    return it->second[map_.index(to)];
  }

 private:
  std::vector<int> bfs(Cell from) const {
    std::vector<int> d(map_.cellCount(), -1);
    std::vector<int> queue{map_.index(from)};
    d[queue[0]] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Cell c = map_.cellAt(queue[head]);
      for (int k = 0; k < 4; ++k) {
        const Cell n{c.x + kDx[k], c.y + kDy[k]};
        if (map_.blocked(n) || d[map_.index(n)] >= 0) continue;
        d[map_.index(n)] = d[queue[head]] + 1;
        queue.push_back(map_.index(n));
      }
    }
    return d;
  }

  const GridMap& map_;
  std::map<int, std::vector<int>> tables_;
};

struct Robot {
  Trajectory full;  // the whole run so far, its last waypoint where the current trajectory ends
  Cell at;          // where the current trajectory ends
  double freeAt = 0.0;
};

class TokenPassing {
 public:
  TokenPassing(const Scenario& s, const LifelongOptions& o)
      : s_(s),
        o_(o),
        planner_(s.map, o.planner, o.delta),
        index_(s.map.width(), s.map.height()),
        distances_(s.map),
        endCount_(s.map.cellCount(), 0),
        endpoints_(s.map.cellCount(), 0),
        taskEndpoint_(s.map.cellCount(), 0) {
    for (const Cell& c : s.parking) endpoints_[s.map.index(c)] = 1;
    for (const Task& t : s.tasks) {
      for (const Cell& c : t.errands) {
        endpoints_[s.map.index(c)] = 1;
        taskEndpoint_[s.map.index(c)] = 1;
      }
    }
    for (const Agent& a : s.agents) occupantRadius_ = std::max(occupantRadius_, a.radius);
    step_ = s.agents.empty() ? 1.0 : 1.0 / s.agents.front().speed;
    horizon_ = o.steps > 0 ? std::min(o.horizon, static_cast<double>(o.steps) * step_) : o.horizon;
    robots_.resize(s.agents.size());
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      Robot& r = robots_[i];
      r.at = s.agents[i].start;
      r.full.points.push_back({0.0, centerOf(r.at)});
      index_.add(static_cast<int>(i), r.full, s.agents[i].radius);
      ++endCount_[s.map.index(r.at)];
    }
    // Released by their times, in scenario order among equal ones; a LoRR problem's first
    // tasks revealed at 0, the others as tasks finish.
    if (s.lorr) {
      for (int k = 0; k < s.lorr->revealCount(static_cast<int>(s.agents.size())); ++k) reveal(0.0);
    } else {
      for (std::size_t k = 0; k < s.tasks.size(); ++k) {
        log_.push_back({});
        log_.back().task = static_cast<int>(k);
        log_.back().released = s.tasks[k].release;
        releases_.push({s.tasks[k].release, static_cast<int>(k)});
      }
    }
  }

  LifelongRun run() {
    const double begin = threadSeconds();
    LifelongRun out;
    double now = 0.0;
    std::string failure;
    while (failure.empty()) {
      while (!releases_.empty() && releases_.top().first <= now) {
        pending_.push_back(releases_.top().second);
        releases_.pop();
      }
      if (now > horizon_) break;
      if (std::isfinite(o_.timeLimit) && threadSeconds() - begin > o_.timeLimit) {
        out.timedOut = true;
        failure = "the time limit of " + std::to_string(o_.timeLimit) +
                  " s ran out at t = " + std::to_string(now);
        break;
      }
      // Until no free robot takes a task or moves: one robot leaving an endpoint may free a
      // task for another at the same instant.
      for (bool changed = true; changed && failure.empty();) {
        changed = false;
        for (std::size_t r = 0; r < robots_.size() && failure.empty(); ++r) {
          if (robots_[r].freeAt <= now && step(static_cast<int>(r), now, failure)) changed = true;
        }
      }
      if (releases_.empty() && pending_.empty()) break;
      double next = releases_.empty() ? kInfinity : releases_.top().first;
      for (const Robot& r : robots_) {
        if (r.freeAt > now) next = std::min(next, r.freeAt);
      }
      if (!std::isfinite(next)) {
        failure = std::to_string(pending_.size()) +
                  " tasks can never be assigned (their endpoints stay occupied), the first '" +
                  s_.tasks[log_[pending_.front()].task].name + "'";
        break;
      }
      now = next;
    }
    const double total = threadSeconds() - begin;

    Plan& plan = out.plan;
    const double end = o_.steps > 0 ? static_cast<double>(o_.steps) * step_ : kInfinity;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Trajectory tr = robots_[i].full;
      tr.simplify();
      if (tr.endTime() > end) tr = cutAt(tr, end);
      plan.schedule.push_back({s_.agents[i].name, std::move(tr), {}});
    }
    // Within a horizon of steps, what happened by its end.
    if (o_.steps > 0) {
      for (TaskRecord& r : log_) {
        if (r.assigned > end) r = TaskRecord{-1, r.released, -1.0, {}, 0.0, r.task};
        while (!r.reached.empty() && r.reached.back() > end) r.reached.pop_back();
      }
    }
    out.log = log_;
    out.metrics = lifelongMetrics(s_, log_);
    out.metrics.planTotal = total;
    out.metrics.parkingMoves = parkingMoves_;
    out.metrics.steps = o_.steps;
    out.metrics.stepMean = o_.steps > 0 ? total / static_cast<double>(o_.steps) : 0.0;
    out.radius = occupantRadius_;
    out.complete = failure.empty() && (o_.steps > 0 || out.metrics.delivered == out.metrics.tasks);
    out.message = failure;
    if (failure.empty() && !out.complete) {
      out.message = std::to_string(out.metrics.tasks - out.metrics.delivered) +
                    " tasks not delivered by the horizon";
    }
    const LifelongMetrics& m = out.metrics;
    plan.stats.set("algorithm", "lifelong-" + o_.planner);
    plan.stats.set("solved", out.complete);
    plan.stats.set("runtime", total);
    plan.stats.set("flowtime", flowtimeOf(plan));
    plan.stats.set("makespan", makespanOf(plan));
    plan.stats.set("tasks", m.tasks);
    plan.stats.set("delivered", m.delivered);
    plan.stats.set("throughput", m.throughput);
    plan.stats.set("service_time_mean", m.serviceMean);
    plan.stats.set("service_time_p95", m.serviceP95);
    plan.stats.set("task_makespan", m.makespan);
    plan.stats.set("plan_time_per_task_mean", m.planMean);
    plan.stats.set("plan_time_per_task_p99", m.planP99);
    plan.stats.set("plan_time_total", m.planTotal);
    plan.stats.set("parking_moves", m.parkingMoves);
    if (o_.steps > 0) plan.stats.set("steps", m.steps);
    plan.stats.set("tasks_finished", m.delivered);
    plan.stats.set("planning_time_per_step_mean", m.stepMean);
    plan.stats.set("planning_time_per_step_max", m.stepMax);
    plan.stats.set("radius", out.radius);
    if (!out.message.empty()) plan.stats.set("message", out.message);
    return out;
  }

 private:
  // Gives free robot r a task or a parking move; false when it rests.
  bool step(int r, double now, std::string& failure) {
    const Cell at = robots_[r].at;
    auto othersEnd = [&](Cell c) { return endCount_[s_.map.index(c)] - (c == at ? 1 : 0) > 0; };
    int best = -1;
    std::size_t bestAt = 0;
    int bestDistance = 0;
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      const Task& t = s_.tasks[log_[pending_[k]].task];
      if (std::any_of(t.errands.begin(), t.errands.end(), othersEnd)) continue;
      const int d = distances_.between(t.pickup(), at);
      if (d < 0) continue;
      if (best < 0 || d < bestDistance) best = pending_[k], bestAt = k, bestDistance = d;
    }
    if (best >= 0) {
      // Timed from here: reading the clock is a system call, too dear for every free robot at
      // every event (the scan above is a few comparisons per waiting task).
      const double begin = threadSeconds();
      const Task& t = s_.tasks[log_[best].task];
      // A first errand where the robot stands is reached now.
      const bool atFirst = t.errands.size() > 1 && t.errands.front() == at;
      const std::vector<Cell> goals(t.errands.begin() + (atFirst ? 1 : 0), t.errands.end());
      Leg leg;
      if (!move(r, now, goals, leg, failure)) return false;
      pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(bestAt));
      TaskRecord& rec = log_[best];
      rec.robot = r;
      rec.assigned = now;
      rec.reached.clear();
      if (atFirst) rec.reached.push_back(now);
      rec.reached.insert(rec.reached.end(), leg.reached.begin(), leg.reached.end());
      rec.planSeconds = threadSeconds() - begin;
      if (s_.lorr) reveal(rec.reached.back());
      if (o_.onTask) o_.onTask(best, rec.planSeconds);
      return true;
    }
    if (!taskEndpoint_[s_.map.index(at)]) return false;
    const bool needed = std::any_of(pending_.begin(), pending_.end(), [&](int k) {
      const std::vector<Cell>& e = s_.tasks[log_[k].task].errands;
      return std::find(e.begin(), e.end(), at) != e.end();
    });
    if (!needed) return false;
    // The nearest parking endpoint no trajectory ends at.
    int bestPark = -1, parkDistance = 0;
    for (std::size_t k = 0; k < s_.parking.size(); ++k) {
      const Cell c = s_.parking[k];
      if (endCount_[s_.map.index(c)] > 0) continue;
      const int d = distances_.between(at, c);
      if (d < 0) continue;
      if (bestPark < 0 || d < parkDistance) bestPark = static_cast<int>(k), parkDistance = d;
    }
    if (bestPark < 0) return false;
    Leg leg;
    if (!move(r, now, {s_.parking[bestPark]}, leg, failure)) return false;
    ++parkingMoves_;
    return true;
  }

  // Replaces robot r's trajectory from `now` on by one through `goals`.
  bool move(int r, double now, const std::vector<Cell>& goals, Leg& leg, std::string& failure) {
    Robot& robot = robots_[r];
    const Agent& agent = s_.agents[r];
    double horizon = now;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (static_cast<int>(i) != r) horizon = std::max(horizon, robots_[i].freeAt);
    }
    // The robot's old trajectory ends before now: nobody can meet its past any more.
    index_.removeAgent(r);
    if (!planner_.plan(agent, robot.at, now, goals, index_, endpoints_, occupantRadius_,
                       horizon + 1.0, leg, failure)) {
      index_.add(r, restingAt(robot.at, now), agent.radius);
      return false;
    }
    Trajectory tr = leg.trajectory;
    tr.simplify();
    index_.add(r, planner_.indexed(tr), agent.radius);
    auto& pts = robot.full.points;
    pts.insert(pts.end(), tr.points.begin() + (pts.back().t == tr.points[0].t ? 1 : 0),
               tr.points.end());
    --endCount_[s_.map.index(robot.at)];
    robot.at = goals.back();
    ++endCount_[s_.map.index(robot.at)];
    robot.freeAt = tr.endTime();
    return true;
  }

  // The next LoRR task, revealed at time t: the tasks file's lines in order, again and again.
  void reveal(double t) {
    const int id = static_cast<int>(log_.size());
    log_.push_back(revealedTask(s_, log_.size(), t));
    releases_.push({t, id});
  }

  static Trajectory restingAt(Cell c, double t) {
    Trajectory tr;
    tr.points.push_back({t, centerOf(c)});
    return tr;
  }

  const Scenario& s_;
  const LifelongOptions& o_;
  lifelong::SingleRobotPlanner planner_;
  MotionIndex index_;
  Distances distances_;
  std::vector<int> endCount_;               // by cell: trajectories ending there
  std::vector<std::uint8_t> endpoints_;     // by cell: parking and task endpoints
  std::vector<std::uint8_t> taskEndpoint_;  // by cell
  double occupantRadius_ = 0.0;
  std::vector<Robot> robots_;
  double step_ = 1.0;
  double horizon_ = kInfinity;
  // Releases to come, earliest first (then by task id).
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      releases_;
  std::vector<int> pending_;  // released, unassigned tasks in release order
  std::vector<TaskRecord> log_;
  long long parkingMoves_ = 0;
};

}  // namespace

LifelongRun runTokenPassing(const Scenario& scenario, const LifelongOptions& options) {
  TokenPassing tp(scenario, options);
  return tp.run();
}

}  // namespace wfsim::lifelong

// Lifelong PIBT (Okumura, Machida, Défago, Tamura, AIJ 2022): each time step every robot takes
// one unit step on the 4-connected grid (or waits) toward its current errand. Robots are taken
// by priority, the time since their goal last changed; a robot whose best cell is held by one
// that has not moved yet lends it its priority, and when that one finds no cell, tries its next.
// A robot whose best cell is a dead end held by one that wants out backs off and pulls it out
// (swapPartner). Free robots rest where they are, the lowest priority of all.
// The run follows LoRR's loop: the scheduler gives free robots tasks, the robots move, every
// robot standing on its next errand reaches it (one errand per step), and each finished task
// reveals the next one of the tasks file.
//
// A robot's state is its cell; robots that turn add a heading to it (State) and the turning
// actions to successors(), and the rest stays as it is.

#include <algorithm>
#include <array>
#include <cmath>

#include "discrete/corridor.hpp"
#include "discrete/grid_graph.hpp"
#include "engines.hpp"
#include "goal_distances.hpp"
#include "scheduler.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/rng.hpp"

namespace wfsim::lifelong {

namespace {

constexpr int kNone = -1;

// Where a robot is at a time step.
struct State {
  int cell = kNone;
};

struct Robot {
  State state;
  int goal = kNone;                                // the cell it heads for
  const GoalDistances::Dist* distances = nullptr;  // to `goal`
  int task = kNone;                                // its task's log id
  long long goalSince = 0;                         // the step its goal was set
  double tieBreak = 0.0;                           // in [0, 1): a fixed order among equals
};

// Distance-table memory before the least recently used ones go (a warehouse's every goal fits).
constexpr std::size_t kDistanceBudget = std::size_t{3} << 30;

class LifelongPibt {
 public:
  LifelongPibt(const Scenario& s, const LifelongOptions& o)
      : s_(s),
        o_(o),
        graph_(s.map),
        distances_(graph_, kDistanceBudget),
        scheduler_(s, graph_, distances_, o.scheduler),
        rng_(o.seed),
        now_(graph_.cells(), kNone),
        next_(graph_.cells(), kNone) {
    step_ = s.agents.empty() ? 1.0 : 1.0 / s.agents.front().speed;
    robots_.resize(s.agents.size());
    plan_.schedule.resize(s.agents.size());
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      Robot& r = robots_[i];
      r.state.cell = s.map.index(s.agents[i].start);
      r.tieBreak = rng_.uniform();
      setGoal(static_cast<int>(i), r.state.cell, 0);
      plan_.schedule[i].name = s.agents[i].name;
      plan_.schedule[i].trajectory.points.push_back({0.0, centerOf(s.agents[i].start)});
    }
    order_.resize(robots_.size());
    nextOf_.assign(robots_.size(), kNone);
    candidates_.resize(robots_.size());
  }

  LifelongRun run() {
    LifelongRun out;
    // Preprocessing, as LoRR allows before its clock starts: the distance tables of the tasks
    // revealed at the start (where the first step sends the robots).
    const double preBegin = threadSeconds();
    scheduler_.preprocess();
    const double preprocessing = threadSeconds() - preBegin;
    const double begin = threadSeconds();
    const long long cap = o_.steps > 0 ? o_.steps : kNoProgressSteps;
    long long lastProgress = 0;
    std::vector<int> freed;
    for (t_ = 0; t_ < (o_.steps > 0 ? o_.steps : t_ + 1); ++t_) {
      const double stepBegin = threadSeconds();
      // The scheduler gives free robots tasks (the start kit's order: schedule, then plan).
      freed.clear();
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        if (robots_[i].task == kNone) freed.push_back(static_cast<int>(i));
      }
      scheduler_.release(static_cast<double>(t_) * step_);
      for (const auto& [robot, id] :
           scheduler_.assign(freed, cellsOf(), static_cast<double>(t_) * step_)) {
        robots_[robot].task = id;
        setGoal(robot, firstOpenErrand(id), t_);
      }
      planStep();
      const double seconds = threadSeconds() - stepBegin;
      stepMax_ = std::max(stepMax_, seconds);
      stepSeconds_.push_back(seconds);
      if (o_.onTask) o_.onTask(-1, seconds);
      move();
      if (reachErrands()) lastProgress = t_ + 1;
      if (o_.steps == 0 && scheduler_.allDone()) {
        ++t_;
        break;
      }
      if (std::isfinite(o_.timeLimit) && threadSeconds() - begin > o_.timeLimit) {
        out.timedOut = true;
        out.message = "the time limit of " + std::to_string(o_.timeLimit) +
                      " s ran out after step " + std::to_string(t_ + 1);
        ++t_;
        break;
      }
      if (o_.steps == 0 && t_ + 1 - lastProgress >= cap) {
        out.message = "no errand was reached in " + std::to_string(cap) +
                      " steps; stopped at t = " + std::to_string(t_ + 1);
        ++t_;
        break;
      }
    }
    const double total = threadSeconds() - begin;
    out.log = scheduler_.takeLog();
    out.metrics = lifelongMetrics(s_, out.log);
    out.metrics.planTotal = total;
    out.metrics.steps = t_;
    double planning = 0.0;
    for (double x : stepSeconds_) planning += x;
    out.metrics.stepMean = t_ > 0 ? planning / static_cast<double>(t_) : 0.0;
    out.metrics.stepMax = stepMax_;
    // PIBT plans every robot each step, not a task at a time: its time per task is the whole
    // planning time over the tasks finished.
    out.metrics.planMean =
        out.metrics.delivered > 0 ? planning / static_cast<double>(out.metrics.delivered) : 0.0;
    for (const Agent& a : s_.agents) out.radius = std::max(out.radius, a.radius);
    out.complete = out.message.empty();
    out.stepSeconds = std::move(stepSeconds_);
    out.plan = std::move(plan_);
    Plan& plan = out.plan;
    const LifelongMetrics& m = out.metrics;
    plan.stats.set("algorithm", std::string("lifelong-pibt"));
    plan.stats.set("solved", out.complete);
    plan.stats.set("runtime", total);
    plan.stats.set("flowtime", flowtimeOf(plan));
    plan.stats.set("makespan", makespanOf(plan));
    plan.stats.set("scheduler", scheduler_.name());
    plan.stats.set("steps", m.steps);
    plan.stats.set("tasks", m.tasks);
    plan.stats.set("delivered", m.delivered);
    plan.stats.set("tasks_finished", m.delivered);
    plan.stats.set("throughput", m.throughput);
    plan.stats.set("service_time_mean", m.serviceMean);
    plan.stats.set("service_time_p95", m.serviceP95);
    plan.stats.set("task_makespan", m.makespan);
    plan.stats.set("plan_time_per_task_mean", m.planMean);
    plan.stats.set("plan_time_total", m.planTotal);
    plan.stats.set("planning_time_per_step_mean", m.stepMean);
    plan.stats.set("planning_time_per_step_max", m.stepMax);
    plan.stats.set("radius", out.radius);
    plan.stats.set("distance_tables_built", distances_.built());
    plan.stats.set("preprocessing_time", preprocessing);
    if (!out.message.empty()) plan.stats.set("message", out.message);
    return out;
  }

 private:
  static constexpr int kFar = 1 << 20;  // the distance of an unreachable cell

  // Without --steps a run ends when every task is done, or after this many steps without an
  // errand reached (a task no robot can reach).
  static constexpr long long kNoProgressSteps = 100'000;

  std::vector<int> cellsOf() const {
    std::vector<int> cells(robots_.size());
    for (std::size_t i = 0; i < robots_.size(); ++i) cells[i] = robots_[i].state.cell;
    return cells;
  }

  int firstOpenErrand(int id) const {
    const TaskRecord& r = scheduler_.record(id);
    return s_.map.index(taskOf(s_, r).errands[r.reached.size()]);
  }

  // A robot with a task heads for its next errand by its goal's distance table; a free one
  // rests where it is (its goal its cell, one step from each neighbour: no table).
  void setGoal(int i, int goal, long long step) {
    Robot& r = robots_[i];
    if (r.goal == goal && (r.distances != nullptr) == (r.task != kNone)) return;
    if (r.distances) distances_.release(r.goal);
    r.goal = goal;
    r.distances = r.task != kNone ? distances_.hold(goal) : nullptr;
    r.goalSince = step;
  }

  // The cells robot i may be at next: its neighbours and its own (the wait), at most five.
  int successors(int i, std::array<int, 5>& cells) const {
    const int v = robots_[i].state.cell;
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int u = graph_.next(v, k);
      if (u >= 0) cells[n++] = u;
    }
    cells[n++] = v;
    return n;
  }

  // One PIBT step: nextOf_ for every robot.
  void planStep() {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      order_[i] = static_cast<int>(i);
      now_[robots_[i].state.cell] = static_cast<int>(i);
      if (robots_[i].task == kNone) robots_[i].goal = robots_[i].state.cell;
    }
    // Highest priority first: the longest on its way to the current goal; robots without a task
    // last; ties by the fixed random order.
    auto priority = [&](int i) {
      const Robot& r = robots_[i];
      return (r.task == kNone ? -1.0 : static_cast<double>(t_ - r.goalSince)) + r.tieBreak;
    };
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return priority(a) > priority(b); });
    for (int i : order_) {
      if (nextOf_[i] == kNone) plan(i);
    }
  }

  // Steps from `cell` to robot i's goal (a free robot's goal is where it rests).
  int distance(int i, int cell) const {
    const Robot& r = robots_[i];
    if (!r.distances) return cell == r.goal ? 0 : 1;
    const int d = distances_.at(r.distances, cell);
    return d < 0 ? kFar : d;
  }

  bool plan(int i) {
    const Robot& r = robots_[i];
    const int v = r.state.cell;
    std::array<int, 5>& c = candidates_[i];
    const int count = successors(i, c);
    // By distance to the goal; insertion sort of at most five.
    double key[5];
    for (int k = 0; k < count; ++k) {
      // Among cells as near, a free one first (pushing a robot aside costs it a step), then at
      // random.
      key[k] =
          distance(i, c[k]) + (c[k] != v && now_[c[k]] != kNone ? 0.5 : 0.0) + 0.4 * rng_.uniform();
      for (int q = k; q > 0 && key[q] < key[q - 1]; --q) {
        std::swap(key[q], key[q - 1]);
        std::swap(c[q], c[q - 1]);
      }
    }
    // A partner to pull out of a dead end: the robot takes its worst cell first, making room,
    // and the partner follows into its cell.
    const int partner = swapPartner(i);
    if (partner != kNone) std::reverse(c.begin(), c.begin() + count);
    for (int k = 0; k < count; ++k) {
      const int u = c[k];
      if (next_[u] != kNone) continue;
      const int j = now_[u];
      if (j != kNone && j != i && nextOf_[j] == v) continue;  // a swap
      next_[u] = i;
      nextOf_[i] = u;
      if (j != kNone && j != i && nextOf_[j] == kNone && !plan(j)) continue;
      if (k == 0 && partner != kNone && nextOf_[partner] == kNone && next_[v] == kNone) {
        next_[v] = partner;
        nextOf_[partner] = v;
      }
      return true;
    }
    next_[v] = i;
    nextOf_[i] = v;
    return false;
  }

  // The swap operation of lacam3's PIBT (Okumura 2024), kept to dead ends: a robot whose best
  // cell is a dead end held by a robot that wants out, through the first robot's cell, backs off
  // and pulls it out (PIBT alone would hold both forever). lacam::Pibt's wider rule, for corridors
  // too, made lifelong runs on warehouse-20-40-10-2-1's one-cell aisles swap back and forth for
  // good; there plain PIBT pushes the robot ahead along the aisle.
  int degree(int v) const {
    int n = 0;
    for (int k = 0; k < 4; ++k) n += graph_.next(v, k) >= 0 ? 1 : 0;
    return n;
  }

  int onlyWayOn(int v, int from, int& count) const {
    return discrete::onlyWayOn(
        graph_, v, from, count, [&](int u) { return degree(u); },
        [&](int u) { return now_[u] != kNone && robots_[now_[u]].goal == u; });
  }

  int swapPartner(int i) const {
    const int vi = robots_[i].state.cell;
    const int best = candidates_[i][0];
    const int j = now_[best];
    if (j != kNone && j != i && nextOf_[j] == kNone && degree(best) == 1 &&
        distance(j, vi) < distance(j, best) && swapPossible(best, vi)) {
      return j;
    }
    return kNone;
  }

  bool swapPossible(int vPusher, int vPuller) const {
    return discrete::corridorOpens(
        vPusher, vPuller, [&](int v, int from, int& count) { return onlyWayOn(v, from, count); });
  }

  // Every robot to its next cell; the trajectories grow by one step, straight runs and waits
  // merged (a waypoint at each corner, start and end of a wait).
  void move() {
    const double t1 = static_cast<double>(t_ + 1) * step_;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      const int from = r.state.cell, to = nextOf_[i];
      now_[from] = kNone;
      next_[to] = kNone;
      nextOf_[i] = kNone;
      r.state.cell = to;
      auto& pts = plan_.schedule[i].trajectory.points;
      pts.push_back({t1, centerOf(s_.map.cellAt(to))});
      const std::size_t n = pts.size();
      if (n < 3) continue;
      const Waypoint& a = pts[n - 3];
      const Waypoint& m = pts[n - 2];
      const Waypoint& c = pts[n - 1];
      if (((m.p - a.p) * (c.t - m.t) - (c.p - m.p) * (m.t - a.t)).squaredNorm() < 1e-18) {
        pts[n - 2] = c;
        pts.pop_back();
      }
    }
  }

  // At t + 1: every robot on its next errand reaches it; returns whether any did.
  bool reachErrands() {
    const double t1 = static_cast<double>(t_ + 1) * step_;
    bool any = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      if (r.task == kNone || r.state.cell != r.goal) continue;
      any = true;
      if (scheduler_.reach(r.task, t1)) {
        r.task = kNone;
        setGoal(static_cast<int>(i), r.state.cell, t_ + 1);
      } else {
        setGoal(static_cast<int>(i), firstOpenErrand(r.task), t_ + 1);
      }
    }
    return any;
  }

  const Scenario& s_;
  const LifelongOptions& o_;
  discrete::GridGraph graph_;
  GoalDistances distances_;
  Scheduler scheduler_;
  Rng rng_;
  double step_ = 1.0;
  long long t_ = 0;
  double stepMax_ = 0.0;
  std::vector<double> stepSeconds_;
  std::vector<Robot> robots_;
  std::vector<int> order_;
  std::vector<int> now_;     // cell -> robot there, kNone
  std::vector<int> next_;    // cell -> robot going there this step, kNone
  std::vector<int> nextOf_;  // robot -> its next cell, kNone before it is decided
  std::vector<std::array<int, 5>> candidates_;  // robot -> its cells to go to, best first
  Plan plan_;
};

}  // namespace

LifelongRun runPibt(const Scenario& scenario, const LifelongOptions& options) {
  LifelongPibt pibt(scenario, options);
  return pibt.run();
}

}  // namespace wfsim::lifelong

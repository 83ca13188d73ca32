#include "scheduler.hpp"

#include <algorithm>
#include <numeric>

#include "engines.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::lifelong {

namespace {

// The lorr rule's cells searched in one step, all robots together.
constexpr long long kLorrVisits = 5'000'000;

}  // namespace

Scheduler::Scheduler(const Scenario& scenario, const discrete::GridGraph& graph,
                     GoalDistances& distances, const std::string& rule)
    : s_(scenario),
      graph_(graph),
      distances_(distances),
      rule_(rule),
      lorrRule_(rule == "lorr"),
      waitingAt_(graph.cells()),
      robotTasks_(scenario.agents.size(), 0),
      stamp_(graph.cells(), 0),
      depth_(graph.cells(), 0) {
  if (rule_ != "greedy" && rule_ != "lorr") {
    throw InputError("--scheduler", "unknown scheduler '" + rule_ + "' (greedy or lorr)");
  }
  if (s_.lorr && s_.lorr->edition == 2023 && !s_.lorr->taskAssignmentStrategy.empty()) {
    rule_ = "lorr-2023-" + s_.lorr->taskAssignmentStrategy;
  }
  if (s_.lorr) {
    if (s_.lorr->edition != 2023) {
      const int count = s_.lorr->revealCount(static_cast<int>(s_.agents.size()));
      for (int k = 0; k < count; ++k) reveal(0.0);
    }
    return;
  }
  releaseOrder_.resize(s_.tasks.size());
  std::iota(releaseOrder_.begin(), releaseOrder_.end(), 0);
  std::stable_sort(releaseOrder_.begin(), releaseOrder_.end(),
                   [&](int a, int b) { return s_.tasks[a].release < s_.tasks[b].release; });
  log_.resize(s_.tasks.size());
  for (std::size_t k = 0; k < s_.tasks.size(); ++k) {
    log_[k].task = static_cast<int>(k);
    log_[k].released = s_.tasks[k].release;
  }
}

void Scheduler::reveal(double t) {
  const int id = static_cast<int>(log_.size());
  log_.push_back(revealedTask(s_, log_.size(), t));
  wait(id);
}

void Scheduler::wait(int id) {
  const Task& t = taskOf(s_, log_[id]);
  if (lorrRule_) {
    if (chain_.size() <= static_cast<std::size_t>(id)) chain_.resize(id + 1, -1);
    chain_[id] = -1;  // found when first asked (in the scheduler's timed work)
  }
  waitingAt_[static_cast<std::size_t>(s_.map.index(t.pickup()))].push_back(id);
  ++waiting_;
}

void Scheduler::release(double now) {
  while (nextRelease_ < releaseOrder_.size() &&
         s_.tasks[releaseOrder_[nextRelease_]].release <= now) {
    wait(releaseOrder_[nextRelease_++]);
  }
}

int Scheduler::nearestWaiting(int cell) {
  int found = -1;
  searchFrom(cell, [&](int c, int) {
    if (waitingAt_[c].empty()) return false;
    found = c;
    return true;
  });
  return found;
}

int Scheduler::chainOf(int id) {
  if (chain_[id] >= 0) return chain_[id];
  const Task& t = taskOf(s_, log_[id]);
  int steps = 0;
  for (std::size_t k = 1; k < t.errands.size(); ++k) {
    const int d =
        distances_.at(distances_.peek(s_.map.index(t.errands[k])), s_.map.index(t.errands[k - 1]));
    steps += d < 0 ? (1 << 20) : d;
  }
  return chain_[id] = steps;
}

int Scheduler::soonestFinished(int cell, long long& visits) {
  int best = -1;
  long long bestCost = 0;
  searchFrom(cell, [&](int c, int depth) {
    // The errands after the first take no fewer than 0 steps: nothing farther can be sooner.
    if (best >= 0 && depth >= bestCost) return true;
    ++visits;
    for (int id : waitingAt_[c]) {
      const long long cost = static_cast<long long>(depth) + chainOf(id);
      if (best < 0 || cost < bestCost || (cost == bestCost && id < best))
        best = id, bestCost = cost;
    }
    return false;
  });
  return best;
}

std::vector<std::pair<int, int>> Scheduler::assign(const std::vector<int>& freeRobots,
                                                   const std::vector<int>& cells, double now) {
  std::vector<std::pair<int, int>> out;
  const bool lorr2023 = s_.lorr && s_.lorr->edition == 2023;
  const long long m = static_cast<long long>(s_.tasks.size());
  long long visits = 0;
  for (int robot : freeRobots) {
    int id = -1;
    if (lorr2023) {
      const std::string& rule = s_.lorr->taskAssignmentStrategy;
      const long long team = static_cast<long long>(s_.agents.size());
      long long line = -1;
      if (rule == "greedy") {
        if (nextLine_ < m) line = nextLine_++;
      } else {
        line = robot + robotTasks_[robot] * team;
        if (rule != "roundrobin" && line >= m) line = -1;  // roundrobin_fixed: the file once
        line = line < 0 ? -1 : line % m;
      }
      if (line < 0) continue;
      ++robotTasks_[robot];
      id = static_cast<int>(log_.size());
      log_.push_back({});
      log_.back().task = static_cast<int>(line);
      log_.back().released = now;
    } else {
      if (waiting_ == 0) break;
      if (lorrRule_) {
        if (visits >= kLorrVisits) break;  // the rest wait for the next step
        id = soonestFinished(cells[robot], visits);
        if (id < 0) continue;
        std::vector<int>& here = waitingAt_[s_.map.index(taskOf(s_, log_[id]).pickup())];
        here.erase(std::find(here.begin(), here.end(), id));
      } else {
        const int cell = nearestWaiting(cells[robot]);
        if (cell < 0) continue;
        std::vector<int>& here = waitingAt_[cell];
        id = here.front();
        here.erase(here.begin());
      }
      --waiting_;
    }
    TaskRecord& r = log_[id];
    r.robot = robot;
    r.assigned = now;
    out.push_back({robot, id});
  }
  return out;
}

bool Scheduler::reach(int id, double t) {
  TaskRecord& r = log_[id];
  r.reached.push_back(t);
  if (r.reached.size() < taskOf(s_, r).errands.size()) return false;
  ++finished_;
  if (s_.lorr && s_.lorr->edition != 2023) reveal(t);
  return true;
}

void Scheduler::preprocess() {
  for (std::size_t c = 0; c < waitingAt_.size(); ++c) {
    if (waitingAt_[c].empty()) continue;
    distances_.peek(static_cast<int>(c));
    if (lorrRule_) {
      for (int id : waitingAt_[c]) chainOf(id);
    }
  }
}

bool Scheduler::allDone() const {
  if (s_.lorr) return false;
  return finished_ == static_cast<long long>(s_.tasks.size());
}

}  // namespace wfsim::lifelong

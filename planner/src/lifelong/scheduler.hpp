#pragma once

// The task side of a lifelong PIBT run: which tasks are released (by their release times) or
// revealed (as LoRR reveals them), which robot each goes to, and the log of what happened.
// Rules: greedy gives each free robot, in robot order, the waiting task whose first errand is
// nearest to it (breadth-first from the robot, the lowest task id among the nearest); lorr, the
// rule of the LoRR 2024 start kit's default scheduler, the waiting task that it finishes soonest
// (the steps to its first errand and on through its errands, the lowest id among equals), with
// at most kLorrVisits cells searched a step (the others wait for the next, as the start kit's
// rule stops at its time limit; counted in cells, not time, so that runs repeat). A 2023
// LoRR problem assigns as its taskAssignmentStrategy says (roundrobin: robot i's k-th task is
// line i + k x teamSize of the tasks file; greedy: the next line to the next free robot).

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "discrete/grid_graph.hpp"
#include "goal_distances.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim::lifelong {

class Scheduler {
 public:
  Scheduler(const Scenario& scenario, const discrete::GridGraph& graph, GoalDistances& distances,
            const std::string& rule);

  const std::string& name() const { return rule_; }
  // Tasks whose release time has come wait from now on (a scenario with release times).
  void release(double now);
  // Tasks for the free robots (robot indices; `cells` where every robot is): (robot, task id).
  std::vector<std::pair<int, int>> assign(const std::vector<int>& freeRobots,
                                          const std::vector<int>& cells, double now);
  // The robot of task `id` reached its next errand at time t; true when that was its last.
  bool reach(int id, double t);
  const TaskRecord& record(int id) const { return log_[static_cast<std::size_t>(id)]; }
  // Every task of a scenario without endless tasks finished.
  bool allDone() const;
  // Before the clock starts: the distance tables the first step needs (the waiting tasks' first
  // errands and, for lorr, their errands' lengths).
  void preprocess();
  std::vector<TaskRecord> takeLog() { return std::move(log_); }

 private:
  void reveal(double t);
  void wait(int id);
  int nearestWaiting(int cell);
  // The lorr rule's task for a robot at `cell`, or -1; `visits` counts the cells searched.
  int soonestFinished(int cell, long long& visits);
  int chainOf(int id);
  // Breadth-first from `cell` over the free grid: visit(cell, steps) for each cell reached, in
  // order of steps, until it returns true.
  template <class Visit>
  void searchFrom(int cell, Visit visit) {
    if (++run_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      run_ = 1;
    }
    queue_.clear();
    queue_.push_back(cell);
    stamp_[cell] = run_;
    depth_[cell] = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int c = queue_[head];
      if (visit(c, depth_[c])) return;
      for (int k = 0; k < 4; ++k) {
        const int n = graph_.next(c, k);
        if (n < 0 || stamp_[n] == run_) continue;
        stamp_[n] = run_;
        depth_[n] = depth_[c] + 1;
        queue_.push_back(n);
      }
    }
  }

  const Scenario& s_;
  const discrete::GridGraph& graph_;
  GoalDistances& distances_;
  std::string rule_;
  bool lorrRule_ = false;
  std::vector<int> chain_;  // by task id: the steps from its first errand through its last
  std::vector<TaskRecord> log_;
  std::size_t nextRelease_ = 0;  // scenario order by release time
  std::vector<int> releaseOrder_;
  std::vector<std::vector<int>> waitingAt_;  // by the first errand's cell: task ids, ascending
  long long waiting_ = 0;
  long long finished_ = 0;
  // 2023 problems: each robot's tasks so far, and the next line for greedy.
  std::vector<long long> robotTasks_;
  long long nextLine_ = 0;
  // Breadth-first search from a robot.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t run_ = 0;
  std::vector<int> queue_;
  std::vector<int> depth_;  // by cell: steps from the robot, valid where stamp_ is this run's
};

}  // namespace wfsim::lifelong

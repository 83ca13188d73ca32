#pragma once

// Lifelong operation over a stream of tasks of one or more errands, with two kinds of planner:
// - Token Passing (Ma, Li, Kumar, Koenig, AAMAS 2017) for well-formed problems, each robot
//   planned alone against the fixed trajectories of all others with one of the single-robot
//   planners of the one-shot planners (c-repair, aa-repair, c-sipp, aa-sipp);
// - lifelong PIBT (Okumura et al., AIJ 2022) for any problem: every robot one unit step on the
//   4-connected grid each time step toward its current errand, as LoRR's default planner.
// Tasks are released by their release times, or for a LoRR problem revealed as LoRR reveals
// them; a scheduler gives them to free robots.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

struct LifelongOptions {
  std::string planner = "c-repair";  // c-repair | aa-repair | c-sipp | aa-sipp | pibt
  std::string scheduler = "greedy";  // PIBT: greedy (the nearest first errand)
  double horizon = kInfinity;        // Token Passing: no task is assigned after this time
  long long steps = 0;               // stop at time steps x step (0: run until every task is done)
  double timeLimit = kInfinity;      // CPU seconds of planning for the whole run
  double delta = 0.1;                // repair: wait increment
  std::uint64_t seed = 0;            // PIBT's tie-breaking
  // Called after each task is planned (Token Passing) or each step (PIBT, task -1), with its
  // planning time in seconds.
  std::function<void(int task, double seconds)> onTask;
};

// What happened to one task; -1 for what has not happened.
struct TaskRecord {
  int robot = -1;
  double released = -1.0;       // when it was released or revealed
  double assigned = -1.0;       // when the scheduler gave it to its robot
  std::vector<double> reached;  // when each errand was reached, in order (fewer: not yet)
  double planSeconds = 0.0;     // Token Passing: CPU time to assign and plan it
  int task = -1;                // its scenario task (a LoRR run reads the task file again)

  double pickedUp() const { return reached.empty() ? -1.0 : reached.front(); }
};

// The scenario task of log entry `id`: LoRR reads the tasks file again from its start when the
// run has revealed every line.
inline const Task& taskOf(const Scenario& s, const TaskRecord& r) {
  return s.tasks[static_cast<std::size_t>(r.task)];
}
// True when every errand of the task was reached.
inline bool finished(const Scenario& s, const TaskRecord& r) {
  return r.robot >= 0 && r.task >= 0 && r.reached.size() == taskOf(s, r).errands.size();
}
inline double finishTime(const Scenario& s, const TaskRecord& r) {
  return finished(s, r) ? r.reached.back() : -1.0;
}

struct LifelongMetrics {
  long long tasks = 0;      // released or revealed
  long long delivered = 0;  // finished: every errand reached (LoRR's tasks_finished)
  long long parkingMoves = 0;
  long long steps = 0;       // time steps run (PIBT, or the --steps horizon)
  double throughput = 0.0;   // tasks delivered per 100 time units, over the makespan
  double serviceMean = 0.0;  // delivery minus release
  double serviceP95 = 0.0;
  double makespan = 0.0;  // the last delivery
  double planMean = 0.0;  // seconds per task
  double planP99 = 0.0;
  double planTotal = 0.0;  // CPU seconds of the whole run, parking moves included
  double stepMean = 0.0;   // planning seconds per time step: total over steps
  double stepMax = 0.0;    // the most planning one step took (PIBT; Token Passing: 0)
};

struct LifelongRun {
  Plan plan;                    // one trajectory per robot for the whole run; metrics in stats
  std::vector<TaskRecord> log;  // by task id: scenario order, or LoRR's order of revealing
  LifelongMetrics metrics;
  bool complete = false;  // every task delivered (within the horizon), or the steps all run
  bool timedOut = false;  // stopped by the time limit
  double radius = 0.0;    // the largest robot radius the plan keeps apart
  std::vector<double> stepSeconds;  // PIBT: the planning time of each time step
  std::string message;              // why not complete
};

// Token Passing's planners and PIBT.
std::vector<std::string> lifelongPlannerNames();
std::vector<std::string> lifelongSchedulerNames();

// Runs the planner on a lifelong scenario: Token Passing on a well-formed one (refused with one
// line naming the endpoint that breaks well-formedness), PIBT on any. Throws InputError for an
// unknown planner, a scenario without tasks or robots PIBT cannot move in unit steps.
LifelongRun runLifelong(const Scenario& scenario, const LifelongOptions& options);

// The metrics of a task log: throughput, service times, makespan, planning times.
LifelongMetrics lifelongMetrics(const Scenario& scenario, const std::vector<TaskRecord>& log);

// The plan YAML followed by the task log (`tasks:`, one entry per task: its name, id, release,
// robot, assigned and the times its errands were reached), which plan readers skip.
void writeLifelongRun(std::ostream& out, const Scenario& scenario, const LifelongRun& run);

// The task log of a run file, by task id; empty when the file has none. Throws InputError naming
// the file and line when it is malformed or names an unknown task or robot.
std::vector<TaskRecord> readTaskLog(const std::filesystem::path& path, const Scenario& scenario);

// The LoRR output JSON of a run (what PlanViz reads): action model "MAPF" (no rotation; moves
// U = row + 1, D, L, R, W), starts, one action string per robot, the errand events, the
// schedule and the tasks. A PIBT run only: its robots move one cell per step.
void writeLorrOutput(std::ostream& out, const Scenario& scenario, const LifelongRun& run);

}  // namespace wfsim

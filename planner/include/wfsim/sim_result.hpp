#pragma once

// The record of one simulation run, as `wfsim simulate` writes it and `render` and `view` read it:
// plan analysis data without Box2D, so that readers need not link the simulator. The simulator
// (sim/, namespace sim like these records) fills it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim::sim {

enum class Mode { kDetect, kPhysical };

// timed: every robot plays its schedule against the clock. ordered: robots keep the plan's order
// of passage (the dependency graph) and are held instead of colliding.
enum class Execution { kTimed, kOrdered };

// Why an ordered run ended before every robot had reached its goal: no robot moved for
// OrderedExecutor's stuck time (the holds deadlocked), or the step limit (--max-steps).
enum class Unfinished { kNo, kStuck, kStepLimit };

struct Delay {
  int agent = -1;  // scenario index
  double at = 0.0;
  double duration = 0.0;
};

struct Slowdown {
  double probability = 0.0;
  double factor = 1.0;
  std::uint64_t seed = 1;
};

// Before each move of its path every robot stalls with this probability for a duration drawn
// uniformly from [minDuration, maxDuration] (the delay model of MAPF-DP, Ma et al. 2017).
struct Stalls {
  double probability = 0.0;
  double minDuration = 0.0;
  double maxDuration = 0.0;
  std::uint64_t seed = 1;
};

struct ContactRecord {
  double start = 0.0;  // first sample deeper than the tolerance
  double end = 0.0;    // last sample deeper than the tolerance
  int a = -1;
  int b = -1;                    // -1: a wall
  Cell wallCell{};               // when b == -1
  Vec2 position = Vec2::Zero();  // contact point at the deepest sample
  double maxDepth = 0.0;
};

// A step on which the exact swept test of the step's linear motion and Box2D's samples at its
// two ends disagree about an overlap deeper than the tolerance.
struct Disagreement {
  double t = 0.0;  // start of the step
  int a = -1;
  int b = -1;  // -1: a wall
  Cell wallCell{};
  bool sweptSaw = false;  // true: the swept test saw an overlap the samples missed
  double sweptDepth = 0.0;
  double sampledDepth = 0.0;  // Box2D's depth at the end of the step
};

// A span of time in which `agent` was held by a dependency on `waitsFor` (ordered execution).
struct HoldRecord {
  int agent = -1;
  int waitsFor = -1;
  double start = 0.0;
  double end = 0.0;
};

// Per robot: when the plan and the execution reached the goal, and how long dependencies held it.
struct AgentOutcome {
  double plannedArrival = 0.0;
  double arrival = 0.0;
  double held = 0.0;
  bool reached = true;
};

struct SimResult {
  int robotContacts = 0;
  int wallContacts = 0;
  std::vector<ContactRecord> contacts;  // by start time
  double maxTrackingError = 0.0;
  double simulatedTime = 0.0;
  double wallTime = 0.0;
  double cpuTime = 0.0;  // processor time of the run; on a busy machine less than wallTime
  long long steps = 0;
  double realTimeFactor = 0.0;
  int disagreements = 0;                       // steps where the exact swept test and Box2D differ
  std::vector<Disagreement> disagreementList;  // the first kMaxListedDisagreements
  Mode mode = Mode::kDetect;
  double hz = 0.0;
  double tolerance = 0.0;
  // The faults the run applied, so that a renderer can draw the motion that was executed.
  std::vector<Delay> delays;
  std::optional<Slowdown> slowdown;
  std::optional<Stalls> stalls;
  Execution execution = Execution::kTimed;
  double maxAccel = 0.0;
  double maxSpeed = 0.0;
  // What was executed against what was planned.
  std::vector<AgentOutcome> agents;  // scenario order
  double plannedFlowtime = 0.0;
  double plannedMakespan = 0.0;
  double executedFlowtime = 0.0;
  double executedMakespan = 0.0;
  double heldTime = 0.0;  // summed over robots
  bool allReached = true;
  Unfinished unfinished = Unfinished::kNo;
  long long dependencies = 0;   // ordered: size of the dependency graph
  double graphBuildTime = 0.0;  // seconds
  std::vector<HoldRecord> holds;
  // Ordered: the motion executed (detect mode) or the reference the bodies tracked (physical
  // mode), per robot in scenario order; empty for timed runs, whose motion is the faulted plan.
  std::vector<Trajectory> executed;
  // What the run executed (resultDigest), so that render and view refuse a result of another
  // scenario or plan; empty in files older than the record.
  std::string scenarioDigest;
  std::string planDigest;
};

// A fingerprint of everything of a scenario a run depends on (map, agents' names, ends, radii,
// speeds) or of a plan's schedule (names and waypoints), as 16 hex digits: the same on every
// machine.
std::string resultDigest(const Scenario& scenario);
std::string resultDigest(const Plan& plan);

// The first reason `result` is not a run of this scenario and plan (its schedule in scenario
// order), or empty: its digests, or for a file without them its agents' planned arrivals and
// executed starts.
std::string resultMismatch(const SimResult& result, const Scenario& scenario, const Plan& plan);

inline constexpr std::size_t kMaxListedDisagreements = 100;

std::string modeName(Mode mode);
std::string executionName(Execution execution);
// "stuck" or "step_limit" (empty for kNo), as the result file writes it.
std::string unfinishedName(Unfinished unfinished);

// The result file (README, "File formats"); agents are named as in `scenario`. The reader throws
// InputError naming the file, line and field of the first problem.
void writeSimResultFile(const std::filesystem::path& path, const SimResult& result,
                        const Scenario& scenario);
SimResult readSimResultFile(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace wfsim::sim

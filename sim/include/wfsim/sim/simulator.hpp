#pragma once

// Box2D execution of a plan: one dynamic disc body per robot tracks its trajectory; contacts
// deeper than the tolerance are recorded.

#include <optional>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::sim {

struct SimOptions {
  double hz = 240.0;
  Mode mode = Mode::kDetect;
  double tolerance = 1e-4;
  std::vector<Delay> delays;
  std::optional<Slowdown> slowdown;
  std::optional<Stalls> stalls;
  Execution execution = Execution::kTimed;
  double maxAccel = 0.0;  // physical mode: limits of each robot's body, 0 for none
  double maxSpeed = 0.0;
  long long maxSteps = 50'000'000;  // a longer run is refused as bad input rather than hang
};

// Throws InputError naming the flag of the first bad option (step rate, tolerance, body limits
// outside physical mode), as simulate() does before it starts.
void checkSimOptions(const SimOptions& options);

// The schedule must be in scenario order (matchScheduleToScenario). Throws InputError for bad
// options or a malformed schedule.
SimResult simulate(const Scenario& scenario, const Plan& plan, const SimOptions& options);

// One line: steps, contact counts, tracking error, real-time factor.
std::string summaryLine(const SimResult& result);

// Why an unfinished run ended and how many robots it left short of their goals, in one line.
std::string unfinishedMessage(const SimResult& result, long long maxSteps);

// The trajectories the robots of `result`'s run tracked: for an ordered run the executed motion it
// recorded, for a timed one the plan with the run's faults applied. In detect mode these are the
// executed positions; in physical mode they are within the run's max_tracking_error of them.
Plan executedReference(const Plan& plan, const SimResult& result);

}  // namespace wfsim::sim

#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

struct PlannerOptions {
  double delta = 0.1;          // repair: wait increment
  std::string order = "fifo";  // fifo | shortest-first | longest-first | random
  std::uint64_t seed = 1;
  double timeLimit = kInfinity;  // seconds
  double w = 1.1;                // ecbs suboptimality factor
  // ECBS: the most memory its tables and constraint tree may hold; beyond it the search stops
  // with stats "memory_limit_hit".
  double memoryLimitBytes = 2.0 * (1 << 30);
  std::string reschedule = "none";
};

// One interface for every algorithm: solve() returns a plan in the common format, with
// stats "solved" false and a message when it fails.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual Plan solve(const Scenario& scenario, const PlannerOptions& options) = 0;
  // The largest agent radius the planner's model keeps collision-free.
  virtual double maxRadius() const { return 0.5; }
};

// Throws InputError (one line naming the agent) when the planner cannot handle an agent's radius.
void checkSupported(const Planner& planner, const Scenario& scenario);

std::unique_ptr<Planner> makePlanner(const std::string& algorithm);  // throws InputError
std::vector<std::string> plannerNames();

// The agents' indices in priority order.
std::vector<int> priorityOrder(const Scenario& scenario, const PlannerOptions& options);

// Wall-clock deadline for --time-limit.
class Deadline {
 public:
  explicit Deadline(double seconds);
  bool passed() const;
  double elapsed() const;

 private:
  std::chrono::steady_clock::time_point start_;
  double seconds_;
};

// Every agent's start and goal cell except agent `self`'s own, by cell index.
std::vector<std::uint8_t> endpointMask(const Scenario& scenario, int self);

// A failed plan: solved = false and the message in stats "message". Its lower bounds are left
// out (zero), so that a planner that ran out of time returns at once.
Plan failedPlan(const Scenario& scenario, const std::string& algorithm, double runtime,
                const std::string& message);

}  // namespace wfsim

#pragma once

// The planner interface (after OMPL's solve(ptc) and declareParam): a planner declares its
// parameters, receives their values and a deadline, and returns a typed status with its plan.
// runPlanner() is the one evaluation driver: it times solve() and fills the common statistics.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wfsim/lower_bounds.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

// How a run ended. kNotApplicable: the planner's model does not cover the scenario (a radius,
// unequal speeds); that is bad input, not a planning failure.
enum class StatusKind { kSolved, kFailed, kTimeLimit, kMemoryLimit, kNotApplicable };

struct PlannerStatus {
  StatusKind kind = StatusKind::kFailed;
  std::string message;  // empty when solved; otherwise one line, naming the agent if one
  bool solved() const { return kind == StatusKind::kSolved; }
};

// "solved", "failed", "time limit", "memory limit", "not applicable": the plan's `status` stat.
const char* statusName(StatusKind kind);
// The process exit code of the README's table for a status.
int exitCodeOf(StatusKind kind);

// What solve() returns: the status, and in plan the schedule (when solved) and any statistics
// of the planner's own. The driver adds the common statistics.
struct PlannerResult {
  PlannerStatus status;
  Plan plan;
};
PlannerResult failure(StatusKind kind, std::string message);

// A tunable parameter, declared by the planner: the command line's --param NAME=VALUE.
struct ParamSpec {
  enum class Type { kReal, kInteger, kChoice };
  std::string name;
  Type type = Type::kReal;
  std::string defaultValue;  // as written on the command line
  double min = -kInfinity;   // kReal and kInteger: the range
  double max = kInfinity;
  bool minExclusive = false;         // (min, max] rather than [min, max]
  std::vector<std::string> choices;  // kChoice: the enumeration's names, in its order
  std::string help;
};
ParamSpec realParam(std::string name, double defaultValue, double min, double max, std::string help,
                    bool minExclusive = false);
ParamSpec integerParam(std::string name, long long defaultValue, long long min, long long max,
                       std::string help);
ParamSpec choiceParam(std::string name, std::vector<std::string> choices, std::size_t defaultIndex,
                      std::string help);

// One run's values of a planner's declared parameters (the defaults unless set), and the seed
// every planner may draw from.
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(std::vector<ParamSpec> specs);
  // Parses and checks one value; throws InputError naming `where` (default "--param KEY").
  void set(const std::string& key, const std::string& value, const std::string& where = "");
  bool declares(const std::string& key) const;

  double real(const std::string& name) const;
  long long integer(const std::string& name) const;
  // The index of the chosen name in the spec's choices, as the planner's enum.
  template <class Enum>
  Enum choice(const std::string& name) const {
    return static_cast<Enum>(choiceIndex(name));
  }
  std::size_t choiceIndex(const std::string& name) const;
  const std::string& text(const std::string& name) const;  // the value as written

  const std::vector<ParamSpec>& specs() const { return specs_; }
  std::uint64_t seed = 1;

 private:
  std::size_t find(const std::string& name) const;  // throws std::logic_error when undeclared
  std::vector<ParamSpec> specs_;
  std::vector<std::string> text_;
  std::vector<double> number_;  // the parsed value, or the choice's index
};

// The termination condition: wall-clock seconds from construction (kInfinity for none).
class Deadline {
 public:
  explicit Deadline(double seconds);
  bool passed() const;
  double elapsed() const;
  // Seconds left (negative once passed, kInfinity for none).
  double remaining() const;
  // "time limit of X s reached", X the time taken: the one message of a search stopped by it.
  std::string reachedMessage() const;

 private:
  std::chrono::steady_clock::time_point start_;
  double seconds_;
};

// One interface for every algorithm. A new planner is one source file and one row in
// planner/src/planners.hpp.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // The largest agent radius the planner's model keeps collision-free; the driver returns
  // kNotApplicable above it.
  virtual double maxRadius() const { return 0.5; }
  // Whether its paths take any angle: then its plans are also measured against the any-angle
  // lower bounds, the bound of its own motion model (a 4-connected bound they may beat).
  virtual bool anyAngle() const { return false; }
  virtual std::vector<ParamSpec> parameters() const { return {}; }
  // Checks `deadline` often enough to stop soon after it passes (kTimeLimit).
  virtual PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                              const Deadline& deadline) = 0;
};

std::unique_ptr<Planner> makePlanner(const std::string& algorithm);  // throws InputError
std::vector<std::string> plannerNames();
// The planner's parameters at their defaults.
ParamValues defaultParams(const std::string& algorithm);

// Every agent's start and goal cell except agent `self`'s own, by cell index.
std::vector<std::uint8_t> endpointMask(const Scenario& scenario, int self);

// What the evaluation driver returns: the planner's result with its plan's common statistics
// filled, and the same figures typed.
struct Evaluation {
  PlannerStatus status;
  Plan plan;             // schedule empty unless solved
  double runtime = 0.0;  // seconds in solve()
  LowerBounds lowerBounds;
  std::optional<LowerBounds> anyAngleBounds;  // for an any-angle planner
};

// The evaluation driver: checks the radii, runs solve() under a deadline of `timeLimit` seconds
// and fills the common statistics (status, runtime, flowtime, makespan, lower bounds, for an
// any-angle planner the any-angle ones too, the parameters). A run that ends after the limit is
// kTimeLimit whatever the planner said.
Evaluation runPlanner(Planner& planner, const Scenario& scenario, const ParamValues& params,
                      double timeLimit = kInfinity);
// The same with the named planner at its default parameters.
Evaluation runPlanner(const std::string& algorithm, const Scenario& scenario,
                      double timeLimit = kInfinity);

}  // namespace wfsim

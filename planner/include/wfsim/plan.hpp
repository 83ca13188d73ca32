#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "wfsim/lower_bounds.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

using StatValue = std::variant<bool, long long, double, std::string>;

// Ordered key/value statistics, written in insertion order.
class Statistics {
 public:
  void set(const std::string& key, StatValue value);
  const StatValue* find(const std::string& key) const;
  double number(const std::string& key, double fallback = 0.0) const;
  const std::vector<std::pair<std::string, StatValue>>& items() const { return items_; }

 private:
  std::vector<std::pair<std::string, StatValue>> items_;
};

struct AgentPlan {
  std::string name;
  Trajectory trajectory;
  Statistics stats;  // optional per-agent figures (waits, shifts, ...)
};

// What a plan was made from: the scenario file as its producer was given it, and how many of its
// agents (the first N). Empty and 0 in plan files older than the record.
struct PlanSource {
  std::string scenario;
  int agents = 0;
};

struct Plan {
  PlanSource source;
  Statistics stats;
  std::vector<AgentPlan> schedule;
};

// Sum and maximum over agents of the time each reaches its goal for the last time.
double flowtimeOf(const Plan& plan);
double makespanOf(const Plan& plan);

// Fills the statistics every plan carries: algorithm, solved, runtime, flowtime, makespan, the
// lower bounds and the normalised figures.
// `lowerBounds` (may be null: computed here) are the scenario's; `anyAngle`, when given, adds the
// any-angle bounds and the figures over them (`lb_flowtime_any_angle`, `flowtime_ratio_any_angle`,
// and the same for the makespan).
void fillCommonStatistics(Plan& plan, const Scenario& scenario, const std::string& algorithm,
                          bool solved, double runtimeSeconds,
                          const LowerBounds* lowerBounds = nullptr,
                          const LowerBounds* anyAngle = nullptr);

// Throws InputError when a time of the plan lies beyond the model's range (kMaxTime), where the
// readers refuse it: what the producers of plans check before they claim a run.
void checkTimeRange(const Plan& plan);

// Throws as checkTimeRange does rather than write a plan that does not read back.
void writePlanYaml(std::ostream& out, const Plan& plan);
// The same, every trajectory of unit steps of `unitStep` time units (when > 0) in the compact
// form "steps of T from X,Y: R5 W3 D2 ..." (one move repeated N times a token), which the plan
// readers take as well.
void writePlanYaml(std::ostream& out, const Plan& plan, double unitStep);
// Writes the plan to the output `path` (wfsim/output_file.hpp: a file is replaced whole, never left
// half-written; a device, a FIFO or "-" is written straight through).
void writePlanFile(const std::filesystem::path& path, const Plan& plan);
Plan readPlanFile(const std::filesystem::path& path);
// The same from the text of a plan YAML; `file` names it in messages.
Plan parsePlanYaml(const std::string& yamlText, const std::string& file);

// Orders the schedule like the scenario's agents; throws InputError when an agent is missing or
// unknown.
void matchScheduleToScenario(Plan& plan, const Scenario& scenario, const std::string& where);

}  // namespace wfsim

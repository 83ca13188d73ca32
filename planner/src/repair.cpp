#include "planners.hpp"

namespace wfsim {

namespace {

class RepairPlanner : public Planner {
 public:
  explicit RepairPlanner(bool anyAngle) : anyAngle_(anyAngle) {}
  std::string name() const override { return anyAngle_ ? "aa-repair" : "c-repair"; }
  Plan solve(const Scenario& scenario, const PlannerOptions&) override {
    return failedPlan(scenario, name(), 0.0, "not implemented yet");
  }

 private:
  bool anyAngle_;
};

class NaivePlanner : public Planner {
 public:
  std::string name() const override { return "naive"; }
  Plan solve(const Scenario& scenario, const PlannerOptions&) override {
    return failedPlan(scenario, name(), 0.0, "not implemented yet");
  }
};

}  // namespace

std::unique_ptr<Planner> makeRepairPlanner(bool anyAngle) {
  return std::make_unique<RepairPlanner>(anyAngle);
}
std::unique_ptr<Planner> makeNaivePlanner() {
  return std::make_unique<NaivePlanner>();
}

}  // namespace wfsim

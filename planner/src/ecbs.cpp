#include "planners.hpp"

namespace wfsim {

namespace {

class EcbsPlanner : public Planner {
 public:
  std::string name() const override { return "ecbs"; }
  Plan solve(const Scenario& scenario, const PlannerOptions&) override {
    return failedPlan(scenario, name(), 0.0, "not implemented yet");
  }
};

}  // namespace

std::unique_ptr<Planner> makeEcbsPlanner() {
  return std::make_unique<EcbsPlanner>();
}

}  // namespace wfsim

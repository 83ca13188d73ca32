#include "planners.hpp"
#include "wfsim/errors.hpp"

namespace wfsim {

namespace {

class SippPlanner : public Planner {
 public:
  explicit SippPlanner(bool anyAngle) : anyAngle_(anyAngle) {}
  std::string name() const override { return anyAngle_ ? "aa-sipp" : "c-sipp"; }
  Plan solve(const Scenario& scenario, const PlannerOptions&) override {
    return failedPlan(scenario, name(), 0.0, "not implemented yet");
  }

 private:
  bool anyAngle_;
};

}  // namespace

std::unique_ptr<Planner> makeSippPlanner(bool anyAngle) {
  return std::make_unique<SippPlanner>(anyAngle);
}

}  // namespace wfsim

#include "wfsim/sim/simulator.hpp"

#include <box2d/box2d.h>

#include "wfsim/errors.hpp"

namespace wfsim::sim {

SimResult simulate(const Scenario&, const Plan&, const SimOptions&) {
  throw PlanningError("simulate is not implemented yet");
}

void writeSimResultFile(const std::filesystem::path&, const SimResult&, const Scenario&) {
  throw PlanningError("simulate is not implemented yet");
}

SimResult readSimResultFile(const std::filesystem::path&, const Scenario&) {
  throw PlanningError("simulate is not implemented yet");
}

}  // namespace wfsim::sim

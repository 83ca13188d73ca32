#pragma once

// Factories of the concrete planners; makePlanner() maps the command-line names onto them.

#include <memory>

#include "wfsim/planner.hpp"

namespace wfsim {

std::unique_ptr<Planner> makeRepairPlanner(bool anyAngle);
std::unique_ptr<Planner> makeNaivePlanner();
std::unique_ptr<Planner> makeSippPlanner(bool anyAngle);
std::unique_ptr<Planner> makeEcbsPlanner();

}  // namespace wfsim

#pragma once

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::sim {

// Placeholder until the physics issue lands.
int box2dVersionMajor();

}  // namespace wfsim::sim

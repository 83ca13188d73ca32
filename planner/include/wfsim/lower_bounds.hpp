#pragma once

#include <vector>

#include "wfsim/scenario.hpp"

namespace wfsim {

// Breadth-first distances (4-connected, unit steps) from `source` over free cells; -1 where
// unreachable. `extraBlocked` (may be null) marks further cells as blocked, by cell index.
std::vector<int> bfsDistances(const GridMap& map, Cell source,
                              const std::vector<std::uint8_t>* extraBlocked = nullptr);

struct LowerBounds {
  double flowtime = 0.0;
  double makespan = 0.0;
};

// The paper's normalisation: each agent's 4-connected shortest path length ignoring all other
// agents, divided by its speed; summed and maximised.
LowerBounds lowerBounds(const Scenario& scenario);

}  // namespace wfsim

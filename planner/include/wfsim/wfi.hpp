#pragma once

#include <cstdint>
#include <string>

#include "wfsim/rng.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

struct WellFormedReport {
  bool wellFormed = true;
  std::string problem;  // which endpoint breaks it, and how
};

// Well-formed: the free 4-connected grid minus all endpoints is connected, every endpoint has a
// free non-endpoint neighbour, and so every pair of endpoints is joined by a path touching no
// other endpoint.
WellFormedReport checkWellFormed(const Scenario& scenario);

enum class Layout { kRandom, kWarehouse };

// Draws a well-formed scenario with `agents` agents. Throws InputError when the map cannot hold
// that many.
Scenario generateWellFormed(const GridMap& map, const std::string& mapFile, int agents,
                            std::uint64_t seed, Layout layout);

}  // namespace wfsim

#pragma once

#include <cstdint>
#include <string>

#include "wfsim/endpoint_map.hpp"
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

// Draws a well-formed MAPD scenario on a map with shelves (the blocked cells not joined to the
// map's edge; those are walls): `parking` parking endpoints (at least `agents`) at the margins
// left and right of the shelves (and when those hold too few, above and below them), the robots
// starting on the first of them, task endpoints beside the shelves (every such cell that keeps
// the instance well-formed),
// and `tasks` tasks released as a Poisson stream of `rate` tasks per time unit, their pickups
// and deliveries drawn uniformly among the task endpoints. Throws InputError when the map cannot
// hold them.
Scenario generateLifelong(const GridMap& map, const std::string& mapFile, int agents, int parking,
                          int tasks, double rate, std::uint64_t seed);
// The same on a map that marks its endpoints (pibt2's .map.pd, RHCR's Kiva map): `parking` of
// its parking endpoints drawn at random, the tasks between its task endpoints (the scenario is
// as well-formed as the map's endpoints are: check-wfi tells).
Scenario generateLifelong(const EndpointMap& map, const std::string& mapFile, int agents,
                          int parking, int tasks, double rate, std::uint64_t seed);

}  // namespace wfsim

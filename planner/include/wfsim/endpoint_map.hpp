#pragma once

// Maps of other lifelong planners that mark their endpoints:
// - pibt2's `.map.pd` (Kei18/pibt2, MAPD): the grid alone, `.` free, `T` or `@` blocked, `e` a
//   non-task (parking) endpoint, `s` a task endpoint;
// - RHCR's Kiva map (Jiaoyang-Li/RHCR, `maps/kiva.map`): a line "rows,cols", the number of
//   endpoints, of robot home cells and the maximum time, then the grid, `.` free, `@` blocked,
//   `e` an endpoint (where tasks are), `r` a robot's home (its parking).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wfsim/grid_map.hpp"

namespace wfsim {

struct EndpointMap {
  std::string format;  // "pibt2 .map.pd" or "RHCR Kiva map"
  GridMap map;
  std::vector<Cell> parking;  // in reading order (row by row)
  std::vector<Cell> taskEndpoints;
};

// The endpoint map in `path`, or nothing when it is a MovingAI map (a `.map` whose first line is
// not "rows,cols"). Throws InputError naming the file and line when it is malformed.
std::optional<EndpointMap> loadEndpointMap(const std::filesystem::path& path);

}  // namespace wfsim

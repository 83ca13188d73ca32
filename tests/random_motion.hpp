#pragma once

// Random maps and fixed trajectories for the property tests.

#include "wfsim/grid_map.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim::testing {

inline GridMap randomMap(Rng& rng, int w, int h, double density) {
  GridMap map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) map.setBlocked({x, y}, rng.uniform() < density);
  }
  return map;
}

inline Cell randomCell(Rng& rng, const GridMap& map) {
  return {static_cast<int>(rng.below(map.width())), static_cast<int>(rng.below(map.height()))};
}

// Eight random steps: 4-neighbour moves of 1 to 1.5 time units, or waits; walls are ignored.
inline Trajectory randomTrajectory(Rng& rng, const GridMap& map) {
  Trajectory tr;
  Cell c = randomCell(rng, map);
  double t = rng.uniform(0.0, 2.0);
  tr.points.push_back({t, centerOf(c)});
  for (int k = 0; k < 8; ++k) {
    const int dir = static_cast<int>(rng.below(5));
    if (dir == 4) {
      t += rng.uniform(0.1, 2.0);  // a wait
    } else {
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      const Cell n{c.x + dx[dir], c.y + dy[dir]};
      if (!map.inBounds(n)) continue;
      c = n;
      t += rng.uniform(1.0, 1.5);
    }
    tr.points.push_back({t, centerOf(c)});
  }
  return tr;
}

}  // namespace wfsim::testing

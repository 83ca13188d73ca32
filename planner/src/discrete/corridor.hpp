#pragma once

// Walks along corridors of the grid graph, for the swap operation of PIBT (lacam3, Okumura 2024)
// that lets two agents blocking each other in a corridor or a dead end pass: LaCAM's PIBT and
// lifelong PIBT share it, each with its own agents, goals and degrees.

#include "discrete/grid_graph.hpp"

namespace wfsim::discrete {

// The one neighbour of `v` other than `from` and dead ends held by agents at their goals
// (heldDeadEnd(u) says whether u's agent is at its goal), or -1; `count` the number of such
// neighbours. degree(u) is the number of u's free neighbours.
template <class Degree, class HeldDeadEnd>
int onlyWayOn(const GridGraph& graph, int v, int from, int& count, Degree degree,
              HeldDeadEnd heldDeadEnd) {
  count = degree(v);
  int way = -1;
  for (int d = 0; d < 4; ++d) {
    const int u = graph.next(v, d);
    if (u < 0) continue;
    if (u == from || (degree(u) == 1 && heldDeadEnd(u))) {
      --count;
    } else {
      way = u;
    }
  }
  return way;
}

// True when pulling along the corridor from vPuller away from vPusher reaches a cell with room;
// wayOn(v, from, count) is onlyWayOn with the caller's agents.
template <class WayOn>
bool corridorOpens(int vPusher, int vPuller, WayOn wayOn) {
  const int origin = vPusher;
  while (vPuller != origin) {
    int count = 0;
    const int way = wayOn(vPuller, vPusher, count);
    if (count >= 2) return true;
    if (count <= 0) return false;
    vPusher = vPuller;
    vPuller = way;
  }
  return false;
}

}  // namespace wfsim::discrete

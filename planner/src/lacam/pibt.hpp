#pragma once

// PIBT (Okumura et al., AIJ 2022) as LaCAM's configuration generator: one step for all agents,
// each agent in priority order taking its best free neighbour by distance to its goal and, when
// that cell is occupied, lending its priority to the occupant. With the swap operation of lacam3
// (Okumura 2024), which lets two agents that block each other in a corridor pass.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "discrete/distance_table.hpp"
#include "discrete/grid_graph.hpp"
#include "wfsim/rng.hpp"

namespace wfsim::lacam {

// One cell index per agent.
using Config = std::vector<int>;
inline constexpr int kNone = -1;

// What the scatter paths suggest: agent i at `cell` should go next to hint[i][cell].
using Hints = std::vector<std::unordered_map<int, int>>;

// The PIBT runs of one LaCAM successor: each run has its own random stream for the tie-breaking,
// and all start from the configuration loaded, whose cells, distances and hints they share.
class Pibt {
 public:
  Pibt(const discrete::GridGraph& graph, const discrete::DistanceTable& dist,
       const std::vector<int>& goals, const std::vector<int>& degree, std::uint64_t seed, int runs,
       bool swap, const Hints* hints);

  int runs() const { return static_cast<int>(rngs_.size()); }
  // The configuration the following steps start from, each agent's moves and their distances
  // looked up once for all the runs; `from` must outlive them. unload() before the next load().
  void load(const Config& from);
  void unload();
  // Run `run`: fills the kNone entries of `to` (the others are the constraint tree's), agents
  // taken in `order`; false when the constraints clash or an agent with a constraint cannot be
  // served.
  bool step(int run, Config& to, const std::vector<int>& order);
  // The sum of the agents' distances to their goals in `to`, a successor of the loaded one.
  long long distanceSum(const Config& to) const;

 private:
  // Agent i's cells to go to (the neighbours of its cell, then the cell), with their distances.
  struct Moves {
    std::array<int, 5> cell;
    std::array<int, 5> dist;
    int count = 0;
    int hint = kNone;  // the scatter path's next cell
  };

  bool plan(int i, Rng& rng, Config& to);
  int swapPartner(int i, const Config& to) const;
  bool swapRequired(int pusher, int puller, int vPusher, int vPuller) const;
  bool swapPossible(int vPusher, int vPuller) const;
  // The one neighbour of `v` other than `from` and dead ends held by agents at their goals, or
  // kNone; `count` the number of such neighbours.
  int onlyWayOn(int v, int from, int& count) const;

  const discrete::GridGraph& graph_;
  const discrete::DistanceTable& dist_;
  const std::vector<int>& goals_;
  const std::vector<int>& degree_;
  std::vector<Rng> rngs_;
  bool swap_;
  const Hints* hints_;
  const Config* from_ = nullptr;
  std::vector<Moves> moves_;  // by agent, for the configuration loaded
  std::vector<int> now_;      // cell -> agent there in the configuration loaded, kNone
  std::vector<int> next_;     // cell -> agent going there in `to`, kNone
  std::vector<std::array<int, 5>> candidates_;  // agent i's moves, best first, in this run
};

}  // namespace wfsim::lacam

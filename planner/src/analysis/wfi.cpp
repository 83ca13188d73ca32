#include "wfsim/wfi.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "discrete/grid_graph.hpp"
#include "wfsim/errors.hpp"

namespace wfsim {

namespace {

// Labels the components of the free grid minus the endpoints; -1 for blocked cells and endpoints.
int labelComponents(const GridMap& map, const std::vector<std::uint8_t>& endpoint,
                    std::vector<int>& label) {
  label.assign(map.cellCount(), -1);
  std::vector<int> stack;
  int count = 0;
  for (int i = 0; i < map.cellCount(); ++i) {
    if (label[i] >= 0 || endpoint[i] || map.blocked(map.cellAt(i))) continue;
    label[i] = count;
    stack.push_back(i);
    while (!stack.empty()) {
      const Cell c = map.cellAt(stack.back());
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        const Cell n = discrete::neighbour(c, k);
        if (map.blocked(n)) continue;
        const int ni = map.index(n);
        if (label[ni] >= 0 || endpoint[ni]) continue;
        label[ni] = count;
        stack.push_back(ni);
      }
    }
    ++count;
  }
  return count;
}

WellFormedReport checkEndpointGraph(const GridMap& map, const std::vector<std::uint8_t>& endpoint,
                                    std::map<int, std::string>& owner);

// Well-formed MAPD (Ma, Li, Kumar, Koenig, AAMAS 2017): finitely many tasks, at least as many
// non-task (parking) endpoints as robots, and any two endpoints, task or not, joined by a path
// that touches no other endpoint.
WellFormedReport checkWellFormedMapd(const Scenario& s) {
  const GridMap& map = s.map;
  if (s.parking.size() < s.agents.size()) {
    return {false, std::to_string(s.parking.size()) + " parking endpoints for " +
                       std::to_string(s.agents.size()) + " robots"};
  }
  std::vector<std::uint8_t> endpoint(map.cellCount(), 0);
  std::map<int, std::string> owner;
  for (const Cell& c : s.parking) {
    endpoint[map.index(c)] = 1;
    owner.emplace(map.index(c), "parking endpoint " + toString(c));
  }
  // A LoRR problem's parking endpoints are its robots' starts.
  if (s.lorr) {
    for (const Agent& a : s.agents) {
      owner[map.index(a.start)] =
          "parking endpoint " + toString(a.start) + " (the start of '" + a.name + "')";
    }
  }
  for (const Task& t : s.tasks) {
    for (std::size_t k = 0; k < t.errands.size(); ++k) {
      const Cell cell = t.errands[k];
      const std::string what =
          t.errands.size() == 2 ? (k == 0 ? "pickup" : "delivery") : "errand " + std::to_string(k);
      const std::string who = what + " " + toString(cell) + " of task '" + t.name + "'";
      if (endpoint[map.index(cell)]) {
        // Scenario files cannot say so (checkTasks), LoRR problems can: robots start anywhere.
        const auto it = owner.find(map.index(cell));
        if (it->second.rfind("parking", 0) == 0) {
          return {false, "the " + who + " is also the " + it->second +
                             " (task and parking endpoints must differ)"};
        }
        continue;
      }
      endpoint[map.index(cell)] = 1;
      owner.emplace(map.index(cell), who);
    }
  }
  return checkEndpointGraph(map, endpoint, owner);
}

}  // namespace

WellFormedReport checkWellFormed(const Scenario& s) {
  if (s.lifelong) return checkWellFormedMapd(s);
  const GridMap& map = s.map;
  std::vector<std::uint8_t> endpoint(map.cellCount(), 0);
  // Each endpoint cell, with a description of whose it is.
  std::map<int, std::string> owner;
  for (const Agent& a : s.agents) {
    endpoint[map.index(a.start)] = 1;
    endpoint[map.index(a.goal)] = 1;
    owner.emplace(map.index(a.start), "start " + toString(a.start) + " of agent '" + a.name + "'");
  }
  // No goal may be another agent's start (goals and starts are distinct among themselves by
  // checkScenario); a robot whose goal is its own start is already there, one endpoint.
  for (const Agent& a : s.agents) {
    if (a.goal == a.start) continue;
    const std::string goal = "goal " + toString(a.goal) + " of agent '" + a.name + "'";
    if (auto it = owner.find(map.index(a.goal)); it != owner.end()) {
      return {false,
              "the " + goal + " is also the " + it->second + " (robots' endpoints must differ)"};
    }
    owner.emplace(map.index(a.goal), goal);
  }
  return checkEndpointGraph(map, endpoint, owner);
}

namespace {

// Whether every pair of the endpoints (marked in `endpoint`, described in `owner`) is joined by
// a path that touches no other endpoint.
WellFormedReport checkEndpointGraph(const GridMap& map, const std::vector<std::uint8_t>& endpoint,
                                    std::map<int, std::string>& owner) {
  std::vector<int> label;
  labelComponents(map, endpoint, label);
  // The components of the non-endpoint grid each endpoint touches, and its endpoint neighbours.
  std::map<int, std::set<int>> touches;
  std::map<int, std::set<int>> adjacentEndpoints;
  for (const auto& [cell, who] : owner) {
    const Cell c = map.cellAt(cell);
    auto& comps = touches[cell];
    for (int k = 0; k < 4; ++k) {
      const Cell n = discrete::neighbour(c, k);
      if (map.blocked(n)) continue;
      const int ni = map.index(n);
      if (endpoint[ni]) {
        adjacentEndpoints[cell].insert(ni);
      } else {
        comps.insert(label[ni]);
      }
    }
    if (comps.empty() && owner.size() > 1) {
      return {false, "the " + who + " has no free neighbour that is not an endpoint"};
    }
  }
  // Fast path: one component touches every endpoint.
  std::set<int> common = touches.begin()->second;
  for (const auto& [cell, comps] : touches) {
    std::set<int> keep;
    std::set_intersection(common.begin(), common.end(), comps.begin(), comps.end(),
                          std::inserter(keep, keep.begin()));
    common = std::move(keep);
    if (common.empty()) break;
  }
  if (!common.empty() || owner.size() <= 1) return {true, ""};
  for (auto i = touches.begin(); i != touches.end(); ++i) {
    for (auto j = std::next(i); j != touches.end(); ++j) {
      if (adjacentEndpoints[i->first].count(j->first)) continue;
      bool shared = false;
      for (int comp : i->second) shared |= j->second.count(comp) > 0;
      if (!shared) {
        return {false, "the " + owner[i->first] + " and the " + owner[j->first] +
                           " are joined by no path that avoids every other endpoint"};
      }
    }
  }
  return {true, ""};
}

}  // namespace

namespace {

// Incrementally adds endpoints while keeping the instance well-formed by construction.
class EndpointDrawer {
 public:
  explicit EndpointDrawer(const GridMap& map)
      : map_(map),
        endpoint_(map.cellCount(), 0),
        stamp_(map.cellCount(), 0),
        owner_(map.cellCount(), 0) {
    // The local test below needs the free grid connected to begin with; otherwise every
    // candidate takes the whole labelling, which answers the same.
    connected_ = labelComponents(map_, endpoint_, label_) == 1;
  }

  // Takes the first cell of `pool` (in order) that keeps the property; removes the tried cells.
  bool drawFrom(std::vector<int>& pool, std::size_t& next, int& chosen) {
    while (next < pool.size()) {
      const int cell = pool[next++];
      if (endpoint_[cell] || !acceptable(cell)) continue;
      endpoint_[cell] = 1;
      chosen = cell;
      return true;
    }
    return false;
  }

 private:
  bool hasFreeNonEndpointNeighbour(int cell) const {
    const Cell c = map_.cellAt(cell);
    for (int k = 0; k < 4; ++k) {
      const Cell n = discrete::neighbour(c, k);
      if (!map_.blocked(n) && !endpoint_[map_.index(n)]) return true;
    }
    return false;
  }

  bool acceptable(int cell) {
    endpoint_[cell] = 1;
    bool ok = hasFreeNonEndpointNeighbour(cell);
    const Cell c = map_.cellAt(cell);
    for (int k = 0; k < 4 && ok; ++k) {
      const Cell n = discrete::neighbour(c, k);
      if (!map_.blocked(n) && endpoint_[map_.index(n)])
        ok = hasFreeNonEndpointNeighbour(map_.index(n));
    }
    if (ok)
      ok = connected_ ? neighboursStayJoined(cell) : labelComponents(map_, endpoint_, label_) == 1;
    endpoint_[cell] = 0;
    return ok;
  }

  // With the free non-endpoint grid connected before `cell` became an endpoint, it stays
  // connected exactly when the cell's free non-endpoint neighbours are still joined. One
  // breadth-first search per neighbour, run in lockstep and merged where they meet, so that the
  // cost is that of the smallest side cut off (or of the detour), not of the whole map.
  bool neighboursStayJoined(int cell) {
    const Cell c = map_.cellAt(cell);
    int seeds = 0;
    int parent[4];
    std::vector<int>* queues[4] = {&queue_[0], &queue_[1], &queue_[2], &queue_[3]};
    std::size_t head[4] = {0, 0, 0, 0};
    if (++run_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      run_ = 1;
    }
    for (int k = 0; k < 4; ++k) {
      const Cell n = discrete::neighbour(c, k);
      if (map_.blocked(n) || endpoint_[map_.index(n)]) continue;
      const int ni = map_.index(n);
      queues[seeds]->clear();
      queues[seeds]->push_back(ni);
      stamp_[ni] = run_;
      owner_[ni] = static_cast<std::uint8_t>(seeds);
      parent[seeds] = seeds;
      ++seeds;
    }
    auto root = [&](int i) {
      while (parent[i] != i) i = parent[i];
      return i;
    };
    int sets = seeds;
    while (sets > 1) {
      for (int i = 0; i < seeds; ++i) {
        std::vector<int>& q = *queues[i];
        if (head[i] == q.size()) continue;
        const Cell u = map_.cellAt(q[head[i]++]);
        for (int k = 0; k < 4; ++k) {
          const Cell n = discrete::neighbour(u, k);
          if (map_.blocked(n)) continue;
          const int ni = map_.index(n);
          if (endpoint_[ni]) continue;
          if (stamp_[ni] != run_) {
            stamp_[ni] = run_;
            owner_[ni] = static_cast<std::uint8_t>(i);
            q.push_back(ni);
          } else if (const int a = root(i), b = root(owner_[ni]); a != b) {
            parent[std::max(a, b)] = std::min(a, b);
            --sets;
          }
        }
      }
      // A set whose searches are all exhausted is a whole component without the others.
      for (int i = 0; i < seeds && sets > 1; ++i) {
        bool exhausted = true;
        for (int j = 0; j < seeds; ++j) {
          if (root(j) == root(i) && head[j] < queues[j]->size()) exhausted = false;
        }
        if (exhausted) return false;
      }
    }
    return true;
  }

  const GridMap& map_;
  std::vector<std::uint8_t> endpoint_;
  std::vector<int> label_;
  bool connected_ = false;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> owner_;
  std::uint32_t run_ = 0;
  std::vector<int> queue_[4];
};

}  // namespace

Scenario generateWellFormed(const GridMap& map, const std::string& mapFile, int agents,
                            std::uint64_t seed, Layout layout) {
  if (agents <= 0) throw InputError("--agents", "must be positive");
  Rng rng(seed);
  std::vector<int> startPool, goalPool;
  if (layout == Layout::kRandom) {
    for (int i = 0; i < map.cellCount(); ++i) {
      if (!map.blocked(map.cellAt(i))) startPool.push_back(i);
    }
    rng.shuffle(startPool);
    goalPool = startPool;
  } else {
    int minX = map.width(), maxX = -1;
    for (int i = 0; i < map.cellCount(); ++i) {
      const Cell c = map.cellAt(i);
      if (map.blocked(c)) minX = std::min(minX, c.x), maxX = std::max(maxX, c.x);
    }
    if (maxX < 0) throw InputError("--layout", "the warehouse layout needs a map with shelves");
    for (int i = 0; i < map.cellCount(); ++i) {
      const Cell c = map.cellAt(i);
      if (map.blocked(c)) continue;
      if (c.x <= minX - 2 || c.x >= maxX + 2) startPool.push_back(i);
      bool besideShelf = false;
      for (int k = 0; k < 4; ++k)
        besideShelf |=
            map.inBounds(discrete::neighbour(c, k)) && map.blocked(discrete::neighbour(c, k));
      if (besideShelf) goalPool.push_back(i);
    }
    rng.shuffle(startPool);
    rng.shuffle(goalPool);
  }
  const int freeCells = map.freeCellCount();
  if (2 * agents > freeCells) {
    throw InputError("--agents", std::to_string(agents) + " agents need " +
                                     std::to_string(2 * agents) +
                                     " distinct endpoints; the map has " +
                                     std::to_string(freeCells) + " free cells");
  }
  EndpointDrawer drawer(map);
  std::vector<int> starts, goals;
  std::size_t nextStart = 0, nextGoal = 0;
  for (int i = 0; i < agents; ++i) {
    int cell = -1;
    if (!drawer.drawFrom(startPool, nextStart, cell)) break;
    starts.push_back(cell);
  }
  for (int i = 0; i < agents && static_cast<int>(starts.size()) == agents; ++i) {
    int cell = -1;
    // Random layout: goals continue along the same shuffled pool after the starts.
    std::vector<int>& pool = layout == Layout::kRandom ? startPool : goalPool;
    std::size_t& next = layout == Layout::kRandom ? nextStart : nextGoal;
    if (!drawer.drawFrom(pool, next, cell)) break;
    goals.push_back(cell);
  }
  if (static_cast<int>(goals.size()) < agents) {
    throw InputError("--agents", "the map cannot hold " + std::to_string(agents) +
                                     " agents as a well-formed instance (placed " +
                                     std::to_string(std::min(starts.size(), goals.size())) + ")");
  }
  Scenario s;
  s.mapFile = mapFile;
  s.map = map;
  for (int i = 0; i < agents; ++i) {
    Agent a;
    a.name = "agent" + std::to_string(i);
    a.start = map.cellAt(starts[i]);
    a.goal = map.cellAt(goals[i]);
    s.agents.push_back(a);
  }
  return s;
}

namespace {

// The zones of a warehouse map, by a rule that holds on any layout: the walls are the blocked
// cells joined (4-connected) to the map's edge, the shelves every other blocked cell. Parking
// pools: the free cells at least two columns left or right of the shelves' extent, then those at
// least two rows above or below it; task endpoints: the other free cells beside a shelf. On a map
// without walls this is the rule the generator always had (so its scenarios stay the same).
struct WarehouseZones {
  std::vector<int> sideMargins, endMargins, besideShelves;
};

WarehouseZones warehouseZones(const GridMap& map) {
  std::vector<std::uint8_t> wall(map.cellCount(), 0);
  std::vector<int> stack;
  for (int i = 0; i < map.cellCount(); ++i) {
    const Cell c = map.cellAt(i);
    const bool edge = c.x == 0 || c.y == 0 || c.x == map.width() - 1 || c.y == map.height() - 1;
    if (edge && map.blocked(c) && !wall[i]) {
      wall[i] = 1;
      stack.push_back(i);
    }
    while (!stack.empty()) {
      const Cell u = map.cellAt(stack.back());
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        const Cell n = discrete::neighbour(u, k);
        if (!map.inBounds(n) || !map.blocked(n) || wall[map.index(n)]) continue;
        wall[map.index(n)] = 1;
        stack.push_back(map.index(n));
      }
    }
  }
  auto shelf = [&](Cell c) { return map.inBounds(c) && map.blocked(c) && !wall[map.index(c)]; };
  int minX = map.width(), maxX = -1, minY = map.height(), maxY = -1;
  for (int i = 0; i < map.cellCount(); ++i) {
    const Cell c = map.cellAt(i);
    if (!shelf(c)) continue;
    minX = std::min(minX, c.x), maxX = std::max(maxX, c.x);
    minY = std::min(minY, c.y), maxY = std::max(maxY, c.y);
  }
  if (maxX < 0) throw InputError("--tasks", "lifelong scenarios need a map with shelves");
  WarehouseZones z;
  for (int i = 0; i < map.cellCount(); ++i) {
    const Cell c = map.cellAt(i);
    if (map.blocked(c)) continue;
    if (c.x <= minX - 2 || c.x >= maxX + 2) {
      z.sideMargins.push_back(i);
      continue;
    }
    if (c.y <= minY - 2 || c.y >= maxY + 2) z.endMargins.push_back(i);
    bool besideShelf = false;
    for (int k = 0; k < 4; ++k) besideShelf |= shelf(discrete::neighbour(c, k));
    if (besideShelf) z.besideShelves.push_back(i);
  }
  return z;
}

// Robots on the first `agents` parking cells, and `tasks` tasks between two distinct task cells
// released as a Poisson stream of `rate` per time unit.
Scenario lifelongScenario(const GridMap& map, const std::string& mapFile, int agents,
                          const std::vector<int>& parkingCells, const std::vector<int>& taskCells,
                          int tasks, double rate, Rng& rng) {
  if (taskCells.size() < 2) {
    throw InputError("--tasks", "the map has room for " + std::to_string(taskCells.size()) +
                                    " task endpoints beside its shelves; a task needs two");
  }
  Scenario s;
  s.mapFile = mapFile;
  s.map = map;
  s.lifelong = true;
  for (int i = 0; i < agents; ++i) {
    Agent a;
    a.name = "agent" + std::to_string(i);
    a.start = a.goal = map.cellAt(parkingCells[i]);
    s.agents.push_back(a);
  }
  for (const int c : parkingCells) s.parking.push_back(map.cellAt(c));
  // Poisson stream: exponential gaps of mean 1 / rate.
  double t = 0.0;
  for (int k = 0; k < tasks; ++k) {
    t += -std::log1p(-rng.uniform()) / rate;
    Task task;
    task.name = "task" + std::to_string(k);
    task.release = t;
    const std::size_t p = rng.below(taskCells.size());
    std::size_t d = rng.below(taskCells.size() - 1);
    if (d >= p) ++d;
    task.errands = {map.cellAt(taskCells[p]), map.cellAt(taskCells[d])};
    s.tasks.push_back(task);
  }
  return s;
}

void checkLifelongCounts(int agents, int tasks, double rate) {
  if (agents <= 0) throw InputError("--agents", "must be positive");
  if (tasks < 0) throw InputError("--tasks", "must not be negative");
  if (!(rate > 0.0) || !std::isfinite(rate)) throw InputError("--task-rate", "must be positive");
}

}  // namespace

Scenario generateLifelong(const GridMap& map, const std::string& mapFile, int agents, int parking,
                          int tasks, double rate, std::uint64_t seed) {
  checkLifelongCounts(agents, tasks, rate);
  parking = std::max(parking, agents);
  Rng rng(seed);
  WarehouseZones zones = warehouseZones(map);
  std::vector<int>& parkingPool = zones.sideMargins;
  std::vector<int>& taskPool = zones.besideShelves;
  rng.shuffle(parkingPool);
  rng.shuffle(taskPool);
  EndpointDrawer drawer(map);
  std::vector<int> parkingCells, taskCells;
  std::size_t next = 0;
  for (int cell = -1; static_cast<int>(parkingCells.size()) < parking &&
                      drawer.drawFrom(parkingPool, next, cell);) {
    parkingCells.push_back(cell);
  }
  // Too few at the sides: the ends above and below the shelves too (drawn only then, so that
  // the scenarios of maps whose sides suffice stay what they were).
  if (static_cast<int>(parkingCells.size()) < parking && !zones.endMargins.empty()) {
    std::vector<int>& ends = zones.endMargins;
    rng.shuffle(ends);
    next = 0;
    for (int cell = -1;
         static_cast<int>(parkingCells.size()) < parking && drawer.drawFrom(ends, next, cell);) {
      parkingCells.push_back(cell);
    }
    // An end cell beside a shelf is parking now, not a task endpoint.
    std::vector<std::uint8_t> isParking(map.cellCount(), 0);
    for (int c : parkingCells) isParking[c] = 1;
    taskPool.erase(
        std::remove_if(taskPool.begin(), taskPool.end(), [&](int c) { return isParking[c] != 0; }),
        taskPool.end());
  }
  if (static_cast<int>(parkingCells.size()) < parking) {
    throw InputError("--agents", "the margins beside the shelves hold only " +
                                     std::to_string(parkingCells.size()) + " of the " +
                                     std::to_string(parking) + " parking endpoints");
  }
  next = 0;
  for (int cell = -1; drawer.drawFrom(taskPool, next, cell);) taskCells.push_back(cell);
  return lifelongScenario(map, mapFile, agents, parkingCells, taskCells, tasks, rate, rng);
}

Scenario generateLifelong(const EndpointMap& m, const std::string& mapFile, int agents, int parking,
                          int tasks, double rate, std::uint64_t seed) {
  checkLifelongCounts(agents, tasks, rate);
  parking = std::max(parking, agents);
  if (static_cast<int>(m.parking.size()) < parking) {
    throw InputError("--agents", "the " + m.format + " marks " + std::to_string(m.parking.size()) +
                                     " parking endpoints, fewer than " + std::to_string(parking));
  }
  Rng rng(seed);
  std::vector<int> parkingCells, taskCells;
  for (const Cell& c : m.parking) parkingCells.push_back(m.map.index(c));
  for (const Cell& c : m.taskEndpoints) taskCells.push_back(m.map.index(c));
  rng.shuffle(parkingCells);
  parkingCells.resize(static_cast<std::size_t>(parking));
  return lifelongScenario(m.map, mapFile, agents, parkingCells, taskCells, tasks, rate, rng);
}

}  // namespace wfsim

#include "lacam/scatter.hpp"

#include <algorithm>
#include <climits>
#include <numeric>
#include <utility>

namespace wfsim::lacam {

namespace {

// Who is where when, over the agents' current paths: the visits (t, agent) of each cell, a bit a
// (cell, t) that anyone visits (paths are bounded, so is t), each path's rest at its goal, and
// collisions counted as lacam3 counts them. The bits are a 16th of a dense table of counts and
// answer most queries, which find nobody, from cache; a count scans the cell's few visits.
class CollisionTable {
 public:
  CollisionTable(int cells, int horizon, const std::vector<std::vector<int>>& paths)
      : paths_(paths),
        horizon_(horizon),
        bits_((static_cast<std::size_t>(cells) * horizon + 63) / 64, 0),
        visits_(cells),
        restFrom_(cells, INT_MAX) {}

  // Collisions of a move from -> to departing at t: agents at `to` at t + 1, agents making the
  // reverse move, agents resting at `to`.
  int cost(int from, int to, int t) const {
    int n = count(to, t + 1) + (restFrom_[to] < t + 1 ? 1 : 0);
    if (from != to && visited(to, t) && visited(from, t + 1)) {
      for (const auto& [time, j] : visits_[to]) {
        const std::vector<int>& p = paths_[j];
        if (time == t && static_cast<int>(p.size()) > t + 1 && p[t + 1] == from) ++n;
      }
    }
    return n;
  }

  void add(int agent) { apply(agent, true); }
  void remove(int agent) { apply(agent, false); }
  long long collisions() const { return collisions_; }

 private:
  std::size_t bit(int cell, int t) const { return static_cast<std::size_t>(cell) * horizon_ + t; }
  bool visited(int cell, int t) const {
    const std::size_t b = bit(cell, t);
    return t < horizon_ && ((bits_[b >> 6] >> (b & 63)) & 1);
  }
  int count(int cell, int t) const {
    if (!visited(cell, t)) return 0;
    int n = 0;
    for (const auto& visit : visits_[cell]) n += visit.first == t ? 1 : 0;
    return n;
  }

  void apply(int agent, bool add) {
    const std::vector<int>& path = paths_[agent];
    if (path.empty()) return;
    const int T = static_cast<int>(path.size()) - 1;
    for (int t = 0; t <= T; ++t) {
      const int v = path[t];
      auto& here = visits_[v];
      const std::size_t b = bit(v, t);
      if (add) {
        if (t > 0) collisions_ += cost(path[t - 1], v, t - 1);
        here.emplace_back(t, agent);
        bits_[b >> 6] |= std::uint64_t{1} << (b & 63);
      } else {
        const auto it = std::find(here.begin(), here.end(), std::pair{t, agent});
        *it = here.back();
        here.pop_back();
        if (std::none_of(here.begin(), here.end(), [&](const auto& x) { return x.first == t; })) {
          bits_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
        }
        if (t > 0) collisions_ -= cost(path[t - 1], v, t - 1);
      }
    }
    restFrom_[path.back()] = add ? T : INT_MAX;
    const int sign = add ? 1 : -1;
    for (int t = T + 1; t < horizon_; ++t) collisions_ += sign * count(path.back(), t);
  }

  const std::vector<std::vector<int>>& paths_;
  int horizon_;  // every path is shorter
  std::vector<std::uint64_t> bits_;
  std::vector<std::vector<std::pair<int, int>>> visits_;  // (t, agent) by cell
  std::vector<int> restFrom_;  // goals are distinct: one resting agent a cell at most
  long long collisions_ = 0;
};

}  // namespace

Hints scatter(const discrete::GridGraph& graph, const discrete::DistanceTable& dist,
              const std::vector<int>& starts, const std::vector<int>& goals, int margin,
              std::uint64_t seed, const Deadline& deadline, double seconds) {
  const int n = static_cast<int>(starts.size());
  const double stopAt = deadline.elapsed() + seconds;
  const auto expired = [&] { return deadline.elapsed() > stopAt || deadline.passed(); };
  std::vector<std::vector<int>> paths(n), kept;
  int horizon = 1;
  for (int i = 0; i < n; ++i) horizon = std::max(horizon, dist.builtRow(i)[starts[i]] + margin + 2);
  CollisionTable table(graph.cells(), horizon, paths);
  std::vector<int> parent(graph.cells(), kNone);
  std::vector<int> used;
  // Open nodes ordered by collisions, f, cell, parent, the smallest first, packed in two words (g
  // is f minus the cell's distance).
  using Node = std::pair<std::uint64_t, std::uint64_t>;
  const auto node = [](int c, int f, int v, int from) {
    return Node{static_cast<std::uint64_t>(c) << 32 | static_cast<std::uint32_t>(f),
                static_cast<std::uint64_t>(v) << 32 | static_cast<std::uint32_t>(from)};
  };
  std::vector<Node> open;  // a heap, its buffer kept between searches
  const std::greater<Node> later;
  Rng rng(seed);
  std::vector<int> order(n);
  long long last = 0;
  for (int round = 0; round < 2 || table.collisions() < last; ++round) {
    last = table.collisions();
    std::iota(order.begin(), order.end(), 0);
    rng.shuffle(order);
    for (int i : order) {
      if (expired()) break;
      const std::vector<int>& d = dist.builtRow(i);
      const int bound = d[starts[i]] + margin;
      table.remove(i);
      open.clear();
      open.push_back(node(0, d[starts[i]], starts[i], starts[i]));
      bool found = false;
      // A* over cells (not time), collisions first, within the bound; the start is not revisited.
      while (!open.empty()) {
        std::pop_heap(open.begin(), open.end(), later);
        const int c = static_cast<int>(open.back().first >> 32);
        const int v = static_cast<int>(open.back().second >> 32);
        const int from = static_cast<int>(open.back().second & 0xffffffffU);
        const int g = static_cast<int>(open.back().first & 0xffffffffU) - d[v];
        open.pop_back();
        if (parent[v] != kNone) continue;
        parent[v] = from;
        used.push_back(v);
        if (v == goals[i]) {
          found = true;
          break;
        }
        for (int k = 0; k < 4; ++k) {
          const int u = graph.next(v, k);
          if (u < 0 || u == starts[i] || parent[u] != kNone || g + 1 + d[u] > bound) continue;
          open.push_back(node(c + table.cost(v, u, g), g + 1 + d[u], u, v));
          std::push_heap(open.begin(), open.end(), later);
        }
      }
      if (found) {
        paths[i].clear();
        for (int v = goals[i];; v = parent[v]) {
          paths[i].push_back(v);
          if (v == starts[i]) break;
        }
        std::reverse(paths[i].begin(), paths[i].end());
      }
      table.add(i);
      for (int v : used) parent[v] = kNone;
      used.clear();
    }
    kept = paths;
    if (table.collisions() == 0 || expired()) break;
  }
  Hints hints(n);
  for (int i = 0; i < n; ++i) {
    for (std::size_t t = 0; t + 1 < kept[i].size(); ++t) hints[i][kept[i][t]] = kept[i][t + 1];
  }
  return hints;
}

}  // namespace wfsim::lacam

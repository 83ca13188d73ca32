#include "lacam/pibt.hpp"

#include "discrete/corridor.hpp"

#include <algorithm>

namespace wfsim::lacam {

Pibt::Pibt(const discrete::GridGraph& graph, const discrete::DistanceTable& dist,
           const std::vector<int>& goals, const std::vector<int>& degree, std::uint64_t seed,
           int runs, bool swap, const Hints* hints)
    : graph_(graph),
      dist_(dist),
      goals_(goals),
      degree_(degree),
      swap_(swap),
      hints_(hints),
      moves_(goals.size()),
      now_(graph.cells(), kNone),
      next_(graph.cells(), kNone),
      candidates_(goals.size()) {
  for (int k = 0; k < runs; ++k) rngs_.emplace_back(seed + k);
}

void Pibt::load(const Config& from) {
  from_ = &from;
  const int n = static_cast<int>(from.size());
  for (int i = 0; i < n; ++i) {
    const int v = from[i];
    now_[v] = i;
    Moves& m = moves_[i];
    const std::vector<int>& d = dist_.builtRow(i);
    m.count = 0;
    for (int k = 0; k < 4; ++k) {
      const int u = graph_.next(v, k);
      if (u < 0) continue;
      m.cell[m.count] = u;
      m.dist[m.count++] = d[u];
    }
    m.cell[m.count] = v;
    m.dist[m.count++] = d[v];
    m.hint = kNone;
    if (hints_) {
      const auto& h = (*hints_)[i];
      if (auto it = h.find(v); it != h.end()) m.hint = it->second;
    }
  }
}

void Pibt::unload() {
  for (int v : *from_) now_[v] = kNone;
  from_ = nullptr;
}

long long Pibt::distanceSum(const Config& to) const {
  long long sum = 0;
  for (std::size_t i = 0; i < to.size(); ++i) {
    const Moves& m = moves_[i];
    int k = 0;
    while (m.cell[k] != to[i]) ++k;
    sum += m.dist[k];
  }
  return sum;
}

bool Pibt::step(int run, Config& to, const std::vector<int>& order) {
  const Config& from = *from_;
  const int n = static_cast<int>(from.size());
  bool ok = true;
  // The constraint tree's moves must not clash among themselves.
  for (int i = 0; i < n && ok; ++i) {
    if (to[i] == kNone) continue;
    const int j = now_[to[i]];
    if (next_[to[i]] != kNone || (j != kNone && j != i && to[j] == from[i])) {
      ok = false;
    } else {
      next_[to[i]] = i;
    }
  }
  Rng& rng = rngs_[run];
  for (std::size_t k = 0; k < order.size() && ok; ++k) {
    const int i = order[k];
    if (to[i] == kNone && !plan(i, rng, to)) ok = false;
  }
  for (int i = 0; i < n; ++i) {
    if (to[i] != kNone) next_[to[i]] = kNone;
  }
  return ok;
}

bool Pibt::plan(int i, Rng& rng, Config& to) {
  const Config& from = *from_;
  const int v = from[i];
  const Moves& m = moves_[i];
  std::array<int, 5>& c = candidates_[i];
  const int count = m.count;
  // By distance to the goal, ties broken at random, the hinted cell first; insertion sort.
  double key[5];
  for (int k = 0; k < count; ++k) {
    const double r = rng.uniform();
    c[k] = m.cell[k];
    key[k] = c[k] == m.hint ? -1.0 : m.dist[k] + r;
    for (int q = k; q > 0 && key[q] < key[q - 1]; --q) {
      std::swap(key[q], key[q - 1]);
      std::swap(c[q], c[q - 1]);
    }
  }
  // A partner to pull along: then the agent takes its worst cell first, making room.
  const int partner = swap_ ? swapPartner(i, to) : kNone;
  if (partner != kNone) std::reverse(c.begin(), c.begin() + count);
  for (int k = 0; k < count; ++k) {
    const int u = c[k];
    if (next_[u] != kNone) continue;
    const int j = now_[u];
    if (j != kNone && to[j] == v) continue;  // a swap
    next_[u] = i;
    to[i] = u;
    if (j != kNone && u != v && to[j] == kNone && !plan(j, rng, to)) continue;
    if (k == 0 && partner != kNone && to[partner] == kNone && next_[v] == kNone) {
      next_[v] = partner;
      to[partner] = v;
    }
    return true;
  }
  next_[v] = i;
  to[i] = v;
  return false;
}

int Pibt::onlyWayOn(int v, int from, int& count) const {
  return discrete::onlyWayOn(
      graph_, v, from, count, [&](int u) { return degree_[u]; },
      [&](int u) { return now_[u] != kNone && goals_[now_[u]] == u; });
}

int Pibt::swapPartner(int i, const Config& to) const {
  const Config& from = *from_;
  const int best = candidates_[i][0];
  const int j = now_[best];
  if (j != kNone && j != i && to[j] == kNone && swapRequired(i, j, from[i], from[j]) &&
      swapPossible(from[j], from[i])) {
    return j;
  }
  // The clearing case (as push and swap): a neighbour behind must let i through first.
  if (best != from[i]) {
    for (int d = 0; d < 4; ++d) {
      const int u = graph_.next(from[i], d);
      if (u < 0) continue;
      const int k = now_[u];
      if (k != kNone && best != from[k] && swapRequired(k, i, from[i], best) &&
          swapPossible(best, from[i])) {
        return k;
      }
    }
  }
  return kNone;
}

// True when the pusher, heading for its goal through the puller's cell, meets the puller in a
// corridor too narrow to pass, and swapping them helps both.
bool Pibt::swapRequired(int pusher, int puller, int vPusher, int vPuller) const {
  const std::vector<int>& dp = dist_.builtRow(pusher);
  while (dp[vPuller] < dp[vPusher]) {
    int count = 0;
    const int way = onlyWayOn(vPuller, vPusher, count);
    if (count >= 2) return false;  // room to pass at vPuller
    if (count <= 0) break;
    vPusher = vPuller;
    vPuller = way;
  }
  const std::vector<int>& dq = dist_.builtRow(puller);
  return dq[vPusher] < dq[vPuller] && (dp[vPusher] == 0 || dp[vPuller] < dp[vPusher]);
}

// True when pulling along the corridor from vPuller away from vPusher reaches a cell with room.
bool Pibt::swapPossible(int vPusher, int vPuller) const {
  return discrete::corridorOpens(
      vPusher, vPuller, [&](int v, int from, int& count) { return onlyWayOn(v, from, count); });
}

}  // namespace wfsim::lacam

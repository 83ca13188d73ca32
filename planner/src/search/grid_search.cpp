#include "wfsim/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "discrete/grid_graph.hpp"
#include "wfsim/collision.hpp"

namespace wfsim {

namespace {

// A 4-ary heap, the entry that `before` all others at the front: shallower than a binary heap, so
// a pop touches fewer cache lines. No two entries of a search are equal (a cell is queued again
// only with a smaller g), so the pops come in the one order of the entries, as from any heap.
template <class T, class Before>
void heapPush(std::vector<T>& heap, const T& x, Before before) {
  std::size_t i = heap.size();
  heap.push_back(x);
  while (i > 0) {
    const std::size_t up = (i - 1) / 4;
    if (!before(x, heap[up])) break;
    heap[i] = heap[up];
    i = up;
  }
  heap[i] = x;
}

template <class T, class Before>
T heapPop(std::vector<T>& heap, Before before) {
  const T top = heap.front();
  const T last = heap.back();
  heap.pop_back();
  const std::size_t n = heap.size();
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    for (std::size_t k = first + 1; k < std::min(first + 4, n); ++k) {
      if (before(heap[k], heap[best])) best = k;
    }
    if (!before(heap[best], last)) break;
    heap[i] = heap[best];
    i = best;
  }
  heap[i] = last;
  return top;
}

}  // namespace

GridSearch::GridSearch(const GridMap& map) : map_(map), node_(map.cellCount()) {}

std::vector<Cell> GridSearch::aStar(Cell start, Cell goal,
                                    const std::vector<std::uint8_t>* extraBlocked,
                                    SearchRule rule) {
  if (rule == SearchRule::kAuthors)
    return authorsSearch<false>(start, goal, -1.0, extraBlocked, -1.0);
  return search<false>(start, goal, -1.0, extraBlocked, -1.0);
}

std::vector<Cell> GridSearch::thetaStar(Cell start, Cell goal, double radius,
                                        const std::vector<std::uint8_t>* extraBlocked,
                                        double occupantRadius, SearchRule rule) {
  if (radius < 0.0) return aStar(start, goal, extraBlocked, rule);
  if (rule == SearchRule::kAuthors)
    return authorsSearch<true>(start, goal, radius, extraBlocked, occupantRadius);
  return search<true>(start, goal, radius, extraBlocked, occupantRadius);
}

std::uint32_t GridSearch::nextRun() {
  if (++run_ >= (1u << 31)) {
    for (NodeState& n : node_) n.mark = 0;
    run_ = 1;
  }
  return run_ << 1;
}

std::vector<Cell> GridSearch::pathTo(int t) const {
  std::vector<Cell> path;
  for (int i = t;; i = node_[i].parent) {
    path.push_back(map_.cellAt(i));
    if (node_[i].parent == i) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// A* (kAnyAngle false) or Theta* with the authors' rules (SearchRule::kAuthors). A cell's g only
// ever drops, by at least 1e-6 (theirs keeps the queued cell otherwise), so a popped entry is live
// when its g is the cell's; the keys are distinct (seq), so the pops come in one order from any
// heap.
template <bool kAnyAngle>
std::vector<Cell> GridSearch::authorsSearch(Cell start, Cell goal, double radius,
                                            const std::vector<std::uint8_t>* extraBlocked,
                                            double occupantRadius) {
  const std::uint32_t touched = nextRun(), closed = touched | 1u;
  const int width = map_.width(), height = map_.height();
  if (map_.blocked(start) || map_.blocked(goal)) return {};
  const int s = map_.index(start), t = map_.index(goal);
  const std::uint8_t* blockedMask = map_.blockedMask().data();
  const std::uint8_t* extra = extraBlocked ? extraBlocked->data() : nullptr;
  const bool discs = extraBlocked && occupantRadius >= 0.0;
  [[maybe_unused]] auto sight = [&](const Vec2& a, const Vec2& b) {
    return discs ? discLineOfSightAmongDiscs(map_, a, b, radius, *extraBlocked, occupantRadius,
                                             /*authorsTouch=*/true)
                 : discLineOfSight(map_, a, b, radius, extraBlocked);
  };
  NodeState* node = node_.data();
  auto touch = [&](int i) -> NodeState& { return touchNode(node[i], touched); };
  const Vec2 goalP = centerOf(goal);
  auto h = [&](Cell c) {
    if constexpr (kAnyAngle) {
      return (centerOf(c) - goalP).norm();
    } else {
      return static_cast<double>(std::abs(c.x - goal.x) + std::abs(c.y - goal.y));
    }
  };
  std::vector<AuthorsEntry>& open = authorsOpen_;
  open.clear();
  std::uint32_t seq = 0;
  const auto before = [](const AuthorsEntry& x, const AuthorsEntry& y) {
    return AuthorsEntry::before(x, y);
  };
  touch(s);
  node[s].g = 0.0;
  node[s].parent = s;
  heapPush(open, AuthorsEntry{h(start), 0.0, s, start.y, seq++}, before);
  // The successors in the order the authors' searches queue them: Theta* +y, +x, -x, -y; A*
  // -y, -x, +x, +y.
  constexpr int kThetaStep[4][2] = {{0, 1}, {1, 0}, {-1, 0}, {0, -1}};
  constexpr int kAStarStep[4][2] = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};
  const auto& kStep = kAnyAngle ? kThetaStep : kAStarStep;
  while (!open.empty()) {
    const AuthorsEntry e = heapPop(open, before);
    NodeState& cur = node[e.cell];
    if (cur.mark == closed || e.g != cur.g) continue;
    cur.mark = closed;
    if (e.cell == t) break;
    const Cell c = map_.cellAt(e.cell);
    [[maybe_unused]] const int par = cur.parent;
    [[maybe_unused]] const bool hasParent = par != e.cell;
    [[maybe_unused]] const Vec2 parP = centerOf(map_.cellAt(par));
    [[maybe_unused]] const double parG = node[par].g;
    for (const auto& step : kStep) {
      const Cell nb{c.x + step[0], c.y + step[1]};
      if (static_cast<unsigned>(nb.x) >= static_cast<unsigned>(width) ||
          static_cast<unsigned>(nb.y) >= static_cast<unsigned>(height))
        continue;
      const int ni = nb.y * width + nb.x;
      if (blockedMask[ni] || (extra && extra[ni] && ni != t && ni != s)) continue;
      NodeState& next = touch(ni);
      if (next.mark == closed) continue;
      double g = cur.g + 1.0;
      // Queued under the cardinal step's f even when the parent's parent is taken.
      const double f = g + h(nb);
      int from = e.cell;
      if constexpr (kAnyAngle) {
        const Vec2 nbP = centerOf(nb);
        if (hasParent && par != ni && sight(parP, nbP)) {
          g = parG + (parP - nbP).norm();
          from = par;
        }
      }
      if (next.g - g < 1e-6) continue;
      next.g = g;
      next.parent = from;
      heapPush(open, AuthorsEntry{f, g, ni, nb.y, seq++}, before);
    }
  }
  if (node[t].mark != closed) return {};
  return pathTo(t);
}

// kAnyAngle false is plain 4-connected A*; true is Lazy Theta* (Nash et al. 2010): a generated
// cell takes its parent's parent on trust, and the line of sight is checked once, on expansion.
// No two entries of a search are equal (a cell is queued again only with a smaller g), so the
// pops come in the one order of the keys, from any heap.
template <bool kAnyAngle>
std::vector<Cell> GridSearch::search(Cell start, Cell goal, double radius,
                                     const std::vector<std::uint8_t>* extraBlocked,
                                     double occupantRadius) {
  const std::uint32_t touched = nextRun(), closed = touched | 1u;
  const int width = map_.width(), height = map_.height();
  // The cell of an index without an integer division (a multiplication, then at most one step).
  const double perRow = 1.0 / width;
  auto cellAt = [&](int i) {
    int y = static_cast<int>(i * perRow);
    if (y * width > i) {
      --y;
    } else if ((y + 1) * width <= i) {
      ++y;
    }
    return Cell{i - y * width, y};
  };
  const std::uint8_t* blockedMask = map_.blockedMask().data();
  const std::uint8_t* extra = extraBlocked ? extraBlocked->data() : nullptr;
  if (map_.blocked(start) || map_.blocked(goal)) return {};
  const int s = map_.index(start), t = map_.index(goal);
  // Neighbour nb (in bounds) at index ni may be entered.
  auto enterable = [&](int ni) {
    return !blockedMask[ni] && !(extra && extra[ni] && ni != t && ni != s);
  };
  NodeState* node = node_.data();
  auto touch = [&](int i) -> NodeState& { return touchNode(node[i], touched); };
  const Vec2 goalP = centerOf(goal);
  using Entry = std::conditional_t<kAnyAngle, AnyAngleEntry, CardinalEntry>;
  std::vector<Entry>& open = [this]() -> std::vector<Entry>& {
    if constexpr (kAnyAngle) {
      return anyAngleOpen_;
    } else {
      return cardinalOpen_;
    }
  }();
  // The entry of cell i (at c) reached with cost g. A*'s f, g and the distance from the line
  // are integers (|cross| < 2 width height <= 2^32), so the packed key orders them exactly.
  auto entry = [&](Cell c, int i, double g) {
    if constexpr (kAnyAngle) {
      return AnyAngleEntry{g + (centerOf(c) - goalP).norm(), g, i};
    } else {
      const std::int64_t gi = static_cast<std::int64_t>(g);
      const std::int64_t f = gi + std::abs(c.x - goal.x) + std::abs(c.y - goal.y);
      const std::int64_t lx = goal.x - start.x, ly = goal.y - start.y;
      const std::int64_t off = std::abs(lx * (c.y - start.y) - ly * (c.x - start.x));
      return CardinalEntry{static_cast<std::uint64_t>(f) << 32 | (0xffffffffu - gi),
                           static_cast<std::uint64_t>(off) << 32 | static_cast<std::uint32_t>(i)};
    }
  };
  auto entryCell = [](const Entry& e) {
    if constexpr (kAnyAngle) {
      return e.cell;
    } else {
      return static_cast<int>(e.lo & 0xffffffffu);
    }
  };
  auto entryG = [](const Entry& e) {
    if constexpr (kAnyAngle) {
      return e.g;
    } else {
      return static_cast<double>(0xffffffffu - (e.hi & 0xffffffffu));
    }
  };
  open.clear();
  touch(s);
  node[s].g = 0.0;
  node[s].parent = s;
  // A closure, not a function pointer, so that the heap's comparisons are inlined.
  const auto before = [](const Entry& x, const Entry& y) { return Entry::before(x, y); };
  heapPush(open, entry(start, s, 0.0), before);
  while (!open.empty()) {
    const Entry n = heapPop(open, before);
    const int ni0 = entryCell(n);
    NodeState& cur = node[ni0];
    if (cur.mark == closed || entryG(n) > cur.g) continue;
    const Cell c = cellAt(ni0);
    if constexpr (kAnyAngle) {
      if (cur.parent != ni0) {
        const Cell par = cellAt(cur.parent);
        const bool adjacent = std::abs(par.x - c.x) + std::abs(par.y - c.y) == 1;
        const Vec2 from = centerOf(par);
        const bool sight =
            adjacent || (extraBlocked && occupantRadius >= 0.0
                             ? discLineOfSightAmongDiscs(map_, from, centerOf(c), radius,
                                                         *extraBlocked, occupantRadius)
                             : discLineOfSight(map_, from, centerOf(c), radius, extraBlocked));
        if (!sight) {
          // No sight from the trusted parent: fall back to the best closed neighbour.
          cur.g = kInfinity;
          for (int k = 0; k < 4; ++k) {
            const Cell nb = discrete::neighbour(c, k);
            if (!map_.inBounds(nb)) continue;
            const int ni = map_.index(nb);
            const NodeState& o = node[ni];
            if (o.mark != closed) continue;
            if (o.g + 1.0 < cur.g) {
              cur.g = o.g + 1.0;
              cur.parent = ni;
            }
          }
        }
      }
    }
    cur.mark = closed;
    if (ni0 == t) break;
    // The parent a successor inherits, and its position, are the same for all four.
    const bool inherit = kAnyAngle && cur.parent != ni0;
    const int par = inherit ? cur.parent : ni0;
    const Vec2 parP = centerOf(inherit ? cellAt(par) : c);
    const double parG = node[par].g;
    for (int k = 0; k < 4; ++k) {
      const Cell nb = discrete::neighbour(c, k);
      if (static_cast<unsigned>(nb.x) >= static_cast<unsigned>(width) ||
          static_cast<unsigned>(nb.y) >= static_cast<unsigned>(height))
        continue;
      const int ni = nb.y * width + nb.x;
      if (!enterable(ni)) continue;
      NodeState& next = touch(ni);
      if (next.mark == closed) continue;
      const double g = inherit ? parG + (parP - centerOf(nb)).norm() : cur.g + 1.0;
      if (g < next.g - 1e-12) {
        next.g = g;
        next.parent = par;
        heapPush(open, entry(nb, ni, g), before);
      }
    }
  }
  if (node[t].mark != closed) return {};
  return pathTo(t);
}

double pathLength(const std::vector<Cell>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += (centerOf(path[i]) - centerOf(path[i - 1])).norm();
  return len;
}

}  // namespace wfsim

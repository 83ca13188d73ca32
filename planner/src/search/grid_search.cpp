#include "wfsim/grid_search.hpp"

#include <algorithm>
#include <cmath>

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

bool GridSearch::OpenNode::operator<(const OpenNode& o) const {
  // Min-heap on f; ties broken towards larger g (deeper nodes), then towards the straight
  // start-goal line, then by cell for determinism.
  if (f != o.f) return f > o.f;
  if (g != o.g) return g < o.g;
  if (offLine != o.offLine) return offLine > o.offLine;
  return cell > o.cell;
}

std::vector<Cell> GridSearch::aStar(Cell start, Cell goal,
                                    const std::vector<std::uint8_t>* extraBlocked) {
  return thetaStar(start, goal, -1.0, extraBlocked, -1.0);
}

// radius < 0 selects plain 4-connected A*; otherwise Lazy Theta* (Nash et al. 2010): a generated
// cell takes its parent's parent on trust, and the line of sight is checked once, on expansion.
std::vector<Cell> GridSearch::thetaStar(Cell start, Cell goal, double radius,
                                        const std::vector<std::uint8_t>* extraBlocked,
                                        double occupantRadius) {
  if (++run_ == 0) {
    for (NodeState& n : node_) n.generation = 0;
    run_ = 1;
  }
  const bool anyAngle = radius >= 0.0;
  const int width = map_.width();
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
  const Vec2 goalP = centerOf(goal);
  auto h = [&](Cell c) {
    if (anyAngle) return (centerOf(c) - goalP).norm();
    return static_cast<double>(std::abs(c.x - goal.x) + std::abs(c.y - goal.y));
  };
  auto touch = [&](int i) -> NodeState& {
    NodeState& n = node_[i];
    if (n.generation != run_) {
      n.generation = run_;
      n.g = kInfinity;
      n.parent = -1;
      n.closed = false;
    }
    return n;
  };
  const Vec2 startP = centerOf(start), line = goalP - startP;
  auto offLine = [&](Cell c) {
    if (anyAngle) return 0.0;  // f rarely ties with the Euclidean heuristic
    const Vec2 d = centerOf(c) - startP;
    return std::abs(line.x() * d.y() - line.y() * d.x());
  };
  std::vector<OpenNode>& open = open_;
  open.clear();
  auto before = [](const OpenNode& x, const OpenNode& y) { return y < x; };
  auto push = [&](const OpenNode& n) { heapPush(open, n, before); };
  touch(s);
  node_[s].g = 0.0;
  node_[s].parent = s;
  push({h(start), 0.0, 0.0, s});
  while (!open.empty()) {
    const OpenNode n = heapPop(open, before);
    NodeState& cur = node_[n.cell];
    if (cur.closed || n.g > cur.g) continue;
    const Cell c = cellAt(n.cell);
    if (anyAngle && cur.parent != n.cell) {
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
          const NodeState& o = node_[ni];
          if (o.generation != run_ || !o.closed) continue;
          if (o.g + 1.0 < cur.g) {
            cur.g = o.g + 1.0;
            cur.parent = ni;
          }
        }
      }
    }
    cur.closed = true;
    if (n.cell == t) break;
    // The parent a successor inherits, and its position, are the same for all four.
    const bool inherit = anyAngle && cur.parent != n.cell;
    const int par = inherit ? cur.parent : n.cell;
    const Vec2 parP = centerOf(inherit ? cellAt(par) : c);
    const double parG = node_[par].g;
    for (int k = 0; k < 4; ++k) {
      const Cell nb = discrete::neighbour(c, k);
      if (!map_.inBounds(nb)) continue;
      const int ni = nb.y * width + nb.x;
      if (!enterable(ni)) continue;
      NodeState& next = touch(ni);
      if (next.closed) continue;
      const double g = inherit ? parG + (parP - centerOf(nb)).norm() : cur.g + 1.0;
      if (g < next.g - 1e-12) {
        next.g = g;
        next.parent = par;
        push({g + h(nb), g, offLine(nb), ni});
      }
    }
  }
  touch(t);
  if (!node_[t].closed) return {};
  std::vector<Cell> path;
  for (int i = t;; i = node_[i].parent) {
    path.push_back(map_.cellAt(i));
    if (node_[i].parent == i) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

double pathLength(const std::vector<Cell>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += (centerOf(path[i]) - centerOf(path[i - 1])).norm();
  return len;
}

}  // namespace wfsim

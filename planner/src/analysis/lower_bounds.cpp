#include "wfsim/lower_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>

#include "discrete/grid_graph.hpp"

namespace wfsim {

std::vector<int> bfsDistances(const GridMap& map, Cell source,
                              const std::vector<std::uint8_t>* extraBlocked) {
  std::vector<int> dist, queue;
  if (map.blocked(source)) return std::vector<int>(map.cellCount(), -1);
  discrete::GridGraph(map).breadthFirst(map.index(source), dist, queue, extraBlocked);
  return dist;
}

GridDistance::GridDistance(const GridMap& map)
    : map_(map), g_(map.cellCount(), 0), seen_(map.cellCount(), 0) {}

int GridDistance::operator()(Cell from, Cell to) {
  if (map_.blocked(from) || map_.blocked(to)) return -1;
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    generation_ = 1;
  }
  auto h = [&](Cell c) { return std::abs(c.x - to.x) + std::abs(c.y - to.y); };
  // Bucket k holds the cells queued with f = h(from) + k; f never decreases (consistency).
  const int f0 = h(from);
  for (auto& b : buckets_) b.clear();
  auto push = [&](int cell, int g, int f) {
    const std::size_t k = static_cast<std::size_t>(f - f0);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    g_[cell] = g;
    seen_[cell] = generation_;
    buckets_[k].push_back(cell);
  };
  push(map_.index(from), 0, f0);
  const int target = map_.index(to);
  for (std::size_t k = 0; k < buckets_.size(); ++k) {
    // Each bucket is a stack: the cells pushed last, the deepest, come first, so that on a plateau
    // of equal f the search runs along one shortest path instead of filling the whole rectangle
    // between the two cells (the distance is the same in any order).
    while (!buckets_[k].empty()) {
      const int cell = buckets_[k].back();
      buckets_[k].pop_back();
      const Cell c = map_.cellAt(cell);
      const int g = g_[cell];
      if (g + h(c) != f0 + static_cast<int>(k)) continue;  // queued again with a smaller g
      if (cell == target) return g;
      for (int d = 0; d < 4; ++d) {
        const Cell n = discrete::neighbour(c, d);
        if (map_.blocked(n)) continue;
        const int ni = map_.index(n);
        if (seen_[ni] == generation_ && g_[ni] <= g + 1) continue;
        push(ni, g + 1, g + 1 + h(n));
      }
    }
  }
  return -1;
}

namespace {

// floor(a / b) for b > 0.
long long floorDiv(long long a, long long b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// The rows j whose open interval (2j - 1, 2j + 1) meets the open interval (lo, hi), lo < hi, both
// given as numerator over the common positive denominator den.
std::pair<long long, long long> rowsMeeting(long long lo, long long hi, long long den) {
  // 2j + 1 > lo / den  <=>  j > (lo - den) / (2 den);  2j - 1 < hi / den  <=>  j < (hi + den) / (2
  // den)
  const long long first = floorDiv(lo - den, 2 * den) + 1;
  const long long last = -floorDiv(-(hi + den), 2 * den) - 1;
  return {first, last};
}

}  // namespace

bool pointSight(const GridMap& map, int x0, int y0, int x1, int y1) {
  if (x0 > x1 || (x0 == x1 && y0 > y1)) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  auto freeAt = [&](long long i, long long j) {
    return map.free({static_cast<int>(i), static_cast<int>(j)});
  };
  // The grid point (2i + 1, 2j + 1) where only two opposite cells are free: no disc passes it.
  auto pinch = [&](long long x2, long long y2) {
    const long long i = (x2 - 1) / 2, j = (y2 - 1) / 2;
    const bool a = freeAt(i, j), b = freeAt(i + 1, j), c = freeAt(i, j + 1),
               d = freeAt(i + 1, j + 1);
    return a == d && b == c && a != b;
  };
  auto odd = [](long long v) { return v % 2 != 0; };
  if (x0 == x1) {  // vertical: within one column, or along the line between two
    if (y0 == y1) return true;
    const auto [first, last] = rowsMeeting(y0, y1, 1);
    for (long long j = first; j <= last; ++j) {
      if (!odd(x0) ? !freeAt(x0 / 2, j) : !freeAt((x0 - 1) / 2, j) && !freeAt((x0 + 1) / 2, j)) {
        return false;
      }
      if (odd(x0) && j < last && pinch(x0, 2 * j + 1)) return false;
    }
    return true;
  }
  const long long dx = x1 - x0, dy = y1 - y0;
  // Column strips [2i - 1, 2i + 1] from the one holding x0 to the one holding x1.
  for (long long i = floorDiv(x0 + 1, 2); 2 * i - 1 < x1; ++i) {
    const long long xa = std::max<long long>(x0, 2 * i - 1),
                    xb = std::min<long long>(x1, 2 * i + 1);
    if (xa >= xb) continue;  // only a point on the strip's edge
    // The segment's y at the strip's right edge, as a numerator over dx: a grid point passed there?
    const long long yb = y0 * dx + (xb - x0) * dy;
    if (xb < x1 && yb % dx == 0 && odd(yb / dx) && pinch(xb, yb / dx)) return false;
    if (dy == 0) {  // horizontal: within one row, or along the line between two
      if (!odd(y0) ? !freeAt(i, y0 / 2) : !freeAt(i, (y0 - 1) / 2) && !freeAt(i, (y0 + 1) / 2)) {
        return false;
      }
      continue;
    }
    const long long ya = y0 * dx + (xa - x0) * dy;
    const auto [first, last] = rowsMeeting(std::min(ya, yb), std::max(ya, yb), dx);
    for (long long j = first; j <= last; ++j) {
      if (!freeAt(i, j)) return false;
    }
  }
  return true;
}

AnyAngleDistance::AnyAngleDistance(const GridMap& map) : map_(map) {
  // A grid point is a convex corner when one of its four cells is blocked. (Where two opposite
  // ones are, no disc passes: pointSight refuses such a point.)
  for (int y = -1; y < map.height(); ++y) {
    for (int x = -1; x < map.width(); ++x) {
      const bool a = map.blocked({x, y}), b = map.blocked({x + 1, y});
      const bool c = map.blocked({x, y + 1}), d = map.blocked({x + 1, y + 1});
      const int n = a + b + c + d;
      if (n != 1) continue;
      // a is the quadrant (-, -), b (+, -), c (-, +), d (+, +).
      corners_.push_back({2 * x + 1, 2 * y + 1, (a || c) ? -1 : 1, (a || b) ? -1 : 1, false, {}});
    }
  }
  g_.assign(corners_.size() + 1, 0.0);
  parent_.assign(corners_.size() + 1, -1);
  seen_.assign(corners_.size() + 1, 0);
}

double AnyAngleDistance::operator()(Cell from, Cell to) {
  if (map_.blocked(from) || map_.blocked(to)) return -1.0;
  const int fx = 2 * from.x, fy = 2 * from.y, tx = 2 * to.x, ty = 2 * to.y;
  auto length = [](int ax, int ay, int bx, int by) { return 0.5 * std::hypot(bx - ax, by - ay); };
  if (pointSight(map_, fx, fy, tx, ty)) return length(fx, fy, tx, ty);
  // The line through corner c towards (x, y) enters neither c's blocked quadrant nor the opposite.
  auto tangent = [](const Corner& c, int x, int y) {
    return static_cast<long long>(x - c.x2) * c.sx * (y - c.y2) * c.sy <= 0;
  };
  // Coming to corner c from (px, py), going on to (x, y) turns around c's blocked cell: a shortest
  // path bends nowhere else.
  auto taut = [](const Corner& c, int px, int py, int x, int y) {
    const long long dx = c.x2 - px, dy = c.y2 - py, ex = x - c.x2, ey = y - c.y2;
    const long long turn = dx * ey - dy * ex;
    const long long side = dx * c.sy - dy * c.sx;
    return turn != 0 && (turn > 0) == (side > 0);
  };
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    generation_ = 1;
  }
  const int goal = static_cast<int>(corners_.size());
  using Entry = std::pair<double, int>;  // f, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto relax = [&](int node, int parent, double g, int x, int y) {
    if (seen_[node] == generation_ && g_[node] <= g) return;
    seen_[node] = generation_;
    g_[node] = g;
    parent_[node] = parent;
    open.push({g + length(x, y, tx, ty), node});
  };
  for (int k = 0; k < goal; ++k) {
    const Corner& c = corners_[k];
    if (tangent(c, fx, fy) && pointSight(map_, fx, fy, c.x2, c.y2)) {
      relax(k, -1, length(fx, fy, c.x2, c.y2), c.x2, c.y2);
    }
  }
  while (!open.empty()) {
    const auto [f, node] = open.top();
    open.pop();
    const double g = g_[node];
    if (node == goal) return g;
    Corner& c = corners_[node];
    if (f > g + length(c.x2, c.y2, tx, ty)) continue;  // queued again with a smaller g
    const int parent = parent_[node];
    const int px = parent < 0 ? fx : corners_[parent].x2,
              py = parent < 0 ? fy : corners_[parent].y2;
    if (tangent(c, tx, ty) && taut(c, px, py, tx, ty) && pointSight(map_, c.x2, c.y2, tx, ty)) {
      relax(goal, node, g + length(c.x2, c.y2, tx, ty), tx, ty);
    }
    if (!c.expanded) {
      c.expanded = true;
      for (int k = 0; k < goal; ++k) {
        const Corner& o = corners_[k];
        if (k != node && tangent(c, o.x2, o.y2) && tangent(o, c.x2, c.y2) &&
            pointSight(map_, c.x2, c.y2, o.x2, o.y2)) {
          c.visible.emplace_back(k, length(c.x2, c.y2, o.x2, o.y2));
        }
      }
    }
    for (const auto& [k, d] : c.visible) {
      const Corner& o = corners_[k];
      if (taut(c, px, py, o.x2, o.y2)) relax(k, node, g + d, o.x2, o.y2);
    }
  }
  return -1.0;
}

namespace {

// Each agent's distance (negative when unreachable: no bound) over its speed, summed and maximised.
template <class Distance>
LowerBounds boundsBy(const Scenario& scenario, Distance distance) {
  LowerBounds lb;
  for (const Agent& a : scenario.agents) {
    const double d = distance(a.goal, a.start);
    const double t = d < 0.0 ? 0.0 : d / a.speed;
    lb.flowtime += t;
    lb.makespan = std::max(lb.makespan, t);
  }
  return lb;
}

}  // namespace

LowerBounds lowerBounds(const Scenario& scenario) {
  return boundsBy(scenario, GridDistance(scenario.map));
}

LowerBounds anyAngleLowerBounds(const Scenario& scenario) {
  return boundsBy(scenario, AnyAngleDistance(scenario.map));
}

}  // namespace wfsim

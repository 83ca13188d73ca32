#include "wfsim/sim/wall_boxes.hpp"

#include "wfsim/collision.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace wfsim::sim {

std::vector<WallBox> wallBoxes(const GridMap& map) {
  const int w = map.width(), h = map.height();
  std::vector<WallBox> boxes;
  // A box grows downwards while the row below has a run with the same columns.
  std::map<std::pair<int, int>, std::size_t> open;  // (x0, x1) -> box still growing
  for (int y = 0; y < h; ++y) {
    std::map<std::pair<int, int>, std::size_t> next;
    for (int x = 0; x < w;) {
      if (map.free({x, y})) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < w && map.blocked({x, y})) ++x;
      const std::pair<int, int> run{x0, x - 1};
      if (auto it = open.find(run); it != open.end()) {
        boxes[it->second].hi.y = y;
        next.emplace(run, it->second);
      } else {
        next.emplace(run, boxes.size());
        boxes.push_back({{x0, y}, {x - 1, y}});
      }
    }
    open = std::move(next);
  }
  // The border ring: full rows above and below, columns left and right between them.
  boxes.push_back({{-1, -1}, {w, -1}});
  boxes.push_back({{-1, h}, {w, h}});
  if (h > 0) {
    boxes.push_back({{-1, 0}, {-1, h - 1}});
    boxes.push_back({{w, 0}, {w, h - 1}});
  }
  return boxes;
}

double segmentBoxDistance(const Vec2& a, const Vec2& b, const WallBox& box) {
  return wfsim::segmentBoxDistance(a, b, box.minCorner(), box.maxCorner());
}

Cell nearestCell(const WallBox& box, const Vec2& p) {
  const Vec2 q = p.cwiseMax(box.minCorner()).cwiseMin(box.maxCorner());
  const int x = std::clamp(static_cast<int>(std::lround(q.x())), box.lo.x, box.hi.x);
  const int y = std::clamp(static_cast<int>(std::lround(q.y())), box.lo.y, box.hi.y);
  return {x, y};
}

}  // namespace wfsim::sim

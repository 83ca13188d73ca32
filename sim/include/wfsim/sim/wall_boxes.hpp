#pragma once

// The map's blocked cells and its border as few axis-aligned boxes, for the static world.

#include <vector>

#include "wfsim/grid_map.hpp"

namespace wfsim::sim {

// The cells lo..hi (inclusive) on both axes.
struct WallBox {
  Cell lo;
  Cell hi;
  Vec2 minCorner() const { return Vec2(lo.x - 0.5, lo.y - 0.5); }
  Vec2 maxCorner() const { return Vec2(hi.x + 0.5, hi.y + 0.5); }
  bool contains(Cell c) const { return c.x >= lo.x && c.x <= hi.x && c.y >= lo.y && c.y <= hi.y; }
};

// Runs of blocked cells merged into boxes, plus a ring one cell thick around the map; every
// blocked cell and every ring cell lies in exactly one box, no free cell in any.
std::vector<WallBox> wallBoxes(const GridMap& map);

// Distance from the segment a-b to the box; 0 when they meet.
double segmentBoxDistance(const Vec2& a, const Vec2& b, const WallBox& box);

// The box's cell holding the point of the box nearest to p.
Cell nearestCell(const WallBox& box, const Vec2& p);

}  // namespace wfsim::sim

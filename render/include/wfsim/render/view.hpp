#pragma once

#include "wfsim/geometry.hpp"
#include "wfsim/grid_map.hpp"

namespace wfsim::render {

// Maps world coordinates (cell (x, y) is the unit square centred at (x, y), row 0 at the top) to
// pixel coordinates (origin at the top-left corner of the picture, y down).
struct ViewTransform {
  double scale = 1.0;  // pixels per cell
  double offsetX = 0.0;
  double offsetY = 0.0;

  Vec2 toPixel(const Vec2& world) const {
    return {offsetX + world.x() * scale, offsetY + world.y() * scale};
  }
};

// Fits the whole map into width x height with a margin, leaving `topBand` pixels free above it
// (for the status line), centred.
ViewTransform fitView(const GridMap& map, int width, int height, int topBand);

}  // namespace wfsim::render

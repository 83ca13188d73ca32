#pragma once

#include <optional>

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

// A rectangle of the world: the map spans [-0.5, W - 0.5] x [-0.5, H - 0.5].
struct Region {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

Region mapRegion(const GridMap& map);

// The cells X0..X1 x Y0..Y1 (inclusive) as a region. Throws InputError naming `flag` when the
// range is empty or reaches outside the map.
Region cellRegion(const GridMap& map, double x0, double y0, double x1, double y1,
                  const char* flag = "--zoom");

// What part of the world a frame shows.
struct ViewOptions {
  std::optional<Region> zoom;  // this part of the map only; with `follow`, the window's size
  int follow = -1;             // keep this robot (scenario index) centred and highlighted
};

// Fits `region` into width x height with a margin, leaving `topBand` pixels free above it and
// `bottomBand` below (status line, legend), centred.
ViewTransform fitRegion(const Region& region, int width, int height, int topBand, int bottomBand);
ViewTransform fitView(const GridMap& map, int width, int height, int topBand, int bottomBand = 0);

// The status band's and the legend band's height for a frame `height` pixels tall.
int bandHeight(int height);

// The frame size, at most maxWidth x maxHeight and at least minWidth wide, whose map area has the
// aspect of `region` (so no half of the frame is empty canvas); both even, for video.
void fittedFrameSize(const Region& region, int maxWidth, int maxHeight, int minWidth, int& width,
                     int& height);

}  // namespace wfsim::render

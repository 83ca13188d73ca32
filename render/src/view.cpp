#include "wfsim/render/view.hpp"

#include <algorithm>

namespace wfsim::render {

ViewTransform fitView(const GridMap& map, int width, int height, int topBand) {
  const double margin = std::max(6.0, 0.02 * std::min(width, height));
  const double availW = std::max(1.0, width - 2.0 * margin);
  const double availH = std::max(1.0, height - topBand - 2.0 * margin);
  const int cols = std::max(1, map.width());
  const int rows = std::max(1, map.height());
  ViewTransform v;
  v.scale = std::min(availW / cols, availH / rows);
  // The map spans [-0.5, cols - 0.5] x [-0.5, rows - 0.5] in world coordinates.
  v.offsetX = margin + 0.5 * (availW - cols * v.scale) + 0.5 * v.scale;
  v.offsetY = topBand + margin + 0.5 * (availH - rows * v.scale) + 0.5 * v.scale;
  return v;
}

}  // namespace wfsim::render

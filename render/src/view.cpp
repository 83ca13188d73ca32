#include "wfsim/render/view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "font.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::render {
namespace {

double marginFor(int width, int height) {
  return std::max(6.0, 0.02 * std::min(width, height));
}

}  // namespace

Region mapRegion(const GridMap& map) {
  return {-0.5, -0.5, std::max(1, map.width()) - 0.5, std::max(1, map.height()) - 0.5};
}

Region cellRegion(const GridMap& map, double x0, double y0, double x1, double y1,
                  const char* flag) {
  auto show = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  const std::string text = show(x0) + ":" + show(y0) + ":" + show(x1) + ":" + show(y1);
  if (!(x0 <= x1) || !(y0 <= y1)) {
    throw InputError(flag, "'" + text + "' is empty: X0 <= X1 and Y0 <= Y1 are needed");
  }
  if (x0 < 0 || y0 < 0 || x1 > map.width() - 1 || y1 > map.height() - 1) {
    throw InputError(flag, "'" + text + "' reaches outside the " + std::to_string(map.width()) +
                               "x" + std::to_string(map.height()) + " map (cells 0.." +
                               std::to_string(map.width() - 1) + " x 0.." +
                               std::to_string(map.height() - 1) + ")");
  }
  return {x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5};
}

ViewTransform fitRegion(const Region& region, int width, int height, int topBand, int bottomBand) {
  const double margin = marginFor(width, height);
  const double availW = std::max(1.0, width - 2.0 * margin);
  const double availH = std::max(1.0, height - topBand - bottomBand - 2.0 * margin);
  const double cols = std::max(1e-6, region.width());
  const double rows = std::max(1e-6, region.height());
  ViewTransform v;
  v.scale = std::min(availW / cols, availH / rows);
  v.offsetX = margin + 0.5 * (availW - cols * v.scale) - region.x0 * v.scale;
  v.offsetY = topBand + margin + 0.5 * (availH - rows * v.scale) - region.y0 * v.scale;
  return v;
}

ViewTransform fitView(const GridMap& map, int width, int height, int topBand, int bottomBand) {
  return fitRegion(mapRegion(map), width, height, topBand, bottomBand);
}

int bandHeight(int height) {
  const int scale = height >= 480 ? 2 : 1;
  return font::kGlyphHeight * scale + 8 * scale;
}

void fittedFrameSize(const Region& region, int maxWidth, int maxHeight, int minWidth, int& width,
                     int& height) {
  const int bands = 2 * bandHeight(maxHeight);
  const double margin = marginFor(maxWidth, maxHeight);
  const double availW = std::max(1.0, maxWidth - 2.0 * margin);
  const double availH = std::max(1.0, maxHeight - bands - 2.0 * margin);
  const double scale =
      std::min(availW / std::max(1e-6, region.width()), availH / std::max(1e-6, region.height()));
  width = static_cast<int>(std::ceil(region.width() * scale + 2.0 * margin));
  height = static_cast<int>(std::ceil(region.height() * scale + bands + 2.0 * margin));
  width = std::clamp(width, std::min(minWidth, maxWidth), maxWidth) & ~1;
  height = std::min(height, maxHeight) & ~1;
}

}  // namespace wfsim::render

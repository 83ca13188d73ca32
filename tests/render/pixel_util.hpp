#pragma once

#include <cstdlib>
#include <ostream>

#include "wfsim/render/image.hpp"
#include "wfsim/render/view.hpp"

namespace wfsim::render {

inline std::ostream& operator<<(std::ostream& out, const Rgba& c) {
  return out << "rgb(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}

// Colour channels within `tolerance` of each other (alpha ignored: frames are opaque).
inline bool near(const Rgba& a, const Rgba& b, int tolerance = 0) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

// The pixel holding world point p.
inline Rgba pixelAt(const Image& image, const ViewTransform& view, const Vec2& p) {
  const Vec2 q = view.toPixel(p);
  return image.at(static_cast<int>(q.x()), static_cast<int>(q.y()));
}

}  // namespace wfsim::render

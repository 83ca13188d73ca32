#pragma once

// CPU-side batches of anti-aliased 2-D shapes and textured quads in pixel coordinates, each drawn
// with one GL call. Edges fade over one pixel (analytic edge alpha): OSMesa has no multisampling.

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "wfsim/geometry.hpp"
#include "wfsim/render/image.hpp"

namespace wfsim::render {

class ShapeBatch {
 public:
  void clear();
  bool empty() const { return indices_.empty(); }
  // Hard-edged axis-aligned rectangle (cells line up with each other, so no fade).
  void rect(double x0, double y0, double x1, double y1, Rgba color);
  void disc(const Vec2& center, double radius, Rgba color);
  void ring(const Vec2& center, double inner, double outer, Rgba color);
  void line(const Vec2& a, const Vec2& b, double width, Rgba color);
  void draw() const;

 private:
  struct Vertex {
    float x, y;
    std::uint8_t rgba[4];
  };
  std::uint32_t vertex(double x, double y, Rgba color, double alpha);
  // Concentric circles (radii ascending, alphas per circle) joined by strips; a leading radius
  // of 0 is a centre vertex.
  void rings(const Vec2& center, const double* radii, const double* alphas, int count, Rgba color);

  std::vector<Vertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::vector<Vec2> cosSin_;  // scratch: the unit circle's vertices
};

// One-pixel aliased lines (GL_LINES): for faint paths at small scales, where llvmpipe draws them
// several times faster than the anti-aliased triangles of ShapeBatch::line.
class LineBatch {
 public:
  void clear() { vertices_.clear(); }
  void line(const Vec2& a, const Vec2& b, Rgba color);
  void draw() const;

 private:
  struct Vertex {
    float x, y;
    std::uint8_t rgba[4];
  };
  std::vector<Vertex> vertices_;
};

class TexturedBatch {
 public:
  void clear() { vertices_.clear(); }
  bool empty() const { return vertices_.empty(); }
  // A quad from (x0, y0) to (x1, y1) showing texture coordinates (u0, v0) to (u1, v1).
  void quad(double x0, double y0, double x1, double y1, double u0, double v0, double u1, double v1,
            Rgba color);
  void draw(GLuint texture) const;

 private:
  struct Vertex {
    float x, y, u, v;
    std::uint8_t rgba[4];
  };
  std::vector<Vertex> vertices_;
};

}  // namespace wfsim::render

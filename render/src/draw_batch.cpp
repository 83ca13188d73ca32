#include "draw_batch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wfsim::render {
namespace {

// Enough segments that the polygon stays within a tenth of a pixel of the circle.
int segmentsFor(double radius) {
  const double n = std::numbers::pi / std::acos(std::max(0.0, 1.0 - 0.1 / std::max(radius, 0.2)));
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 128);
}

}  // namespace

void ShapeBatch::clear() {
  vertices_.clear();
  indices_.clear();
}

std::uint32_t ShapeBatch::vertex(double x, double y, Rgba color, double alpha) {
  const double a = std::clamp(alpha, 0.0, 1.0) * color.a;
  vertices_.push_back({static_cast<float>(x),
                       static_cast<float>(y),
                       {color.r, color.g, color.b, static_cast<std::uint8_t>(std::lround(a))}});
  return static_cast<std::uint32_t>(vertices_.size() - 1);
}

void ShapeBatch::rect(double x0, double y0, double x1, double y1, Rgba color) {
  const std::uint32_t a = vertex(x0, y0, color, 1), b = vertex(x1, y0, color, 1);
  const std::uint32_t c = vertex(x1, y1, color, 1), d = vertex(x0, y1, color, 1);
  indices_.insert(indices_.end(), {a, b, c, a, c, d});
}

void ShapeBatch::rings(const Vec2& center, const double* radii, const double* alphas, int count,
                       Rgba color) {
  const int n = segmentsFor(radii[count - 1]);
  cosSin_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    cosSin_[i] = Vec2(std::cos(angle), std::sin(angle));
  }
  const bool fan = radii[0] <= 0.0;
  const int firstCircle = fan ? 1 : 0;
  const std::uint32_t centre = fan ? vertex(center.x(), center.y(), color, alphas[0]) : 0;
  std::uint32_t previous = 0;
  for (int k = firstCircle; k < count; ++k) {
    const std::uint32_t first = static_cast<std::uint32_t>(vertices_.size());
    for (int i = 0; i < n; ++i) {
      const Vec2 p = center + radii[k] * cosSin_[i];
      vertex(p.x(), p.y(), color, alphas[k]);
    }
    for (int i = 0; i < n; ++i) {
      const std::uint32_t c = first + i, d = first + (i + 1) % n;
      if (k == firstCircle) {
        if (fan) indices_.insert(indices_.end(), {centre, c, d});
      } else {
        const std::uint32_t a = previous + i, b = previous + (i + 1) % n;
        indices_.insert(indices_.end(), {a, b, d, a, d, c});
      }
    }
    previous = first;
  }
}

void ShapeBatch::disc(const Vec2& center, double radius, Rgba color) {
  if (radius >= 0.5) {
    const double radii[] = {0.0, radius - 0.5, radius + 0.5};
    const double alphas[] = {1.0, 1.0, 0.0};
    rings(center, radii, alphas, 3, color);
  } else {
    // Smaller than a pixel: a one-pixel blob with the disc's coverage.
    const double coverage = std::numbers::pi * radius * radius;
    const double radii[] = {0.0, 0.5};
    const double alphas[] = {coverage, 0.0};
    rings(center, radii, alphas, 2, color);
  }
}

void ShapeBatch::ring(const Vec2& center, double inner, double outer, Rgba color) {
  if (outer - inner >= 1.0) {
    const double radii[] = {std::max(0.01, inner - 0.5), inner + 0.5, outer - 0.5, outer + 0.5};
    const double alphas[] = {0.0, 1.0, 1.0, 0.0};
    rings(center, radii, alphas, 4, color);
  } else {
    const double mid = 0.5 * (inner + outer);
    const double radii[] = {std::max(0.01, mid - 0.5), mid, mid + 0.5};
    const double alphas[] = {0.0, outer - inner, 0.0};
    rings(center, radii, alphas, 3, color);
  }
}

void ShapeBatch::line(const Vec2& a, const Vec2& b, double width, Rgba color) {
  const Vec2 d = b - a;
  const double length = d.norm();
  if (length < 1e-9) return;
  const Vec2 n = Vec2(-d.y(), d.x()) / length;
  const double h = 0.5 * width;
  // Cross-section offsets and alphas: a core with a one-pixel fade on each side.
  double offsets[4], alphas[4];
  int count;
  if (h >= 0.5) {
    const double o[] = {-(h + 0.5), -(h - 0.5), h - 0.5, h + 0.5}, al[] = {0, 1, 1, 0};
    std::copy(o, o + 4, offsets), std::copy(al, al + 4, alphas), count = 4;
  } else {
    const double o[] = {-1.0, 0.0, 1.0}, al[] = {0, 2 * h, 0};
    std::copy(o, o + 3, offsets), std::copy(al, al + 3, alphas), count = 3;
  }
  const std::uint32_t first = static_cast<std::uint32_t>(vertices_.size());
  for (int k = 0; k < count; ++k) {
    const Vec2 p = a + n * offsets[k], q = b + n * offsets[k];
    vertex(p.x(), p.y(), color, alphas[k]);
    vertex(q.x(), q.y(), color, alphas[k]);
  }
  for (int k = 0; k + 1 < count; ++k) {
    const std::uint32_t p0 = first + 2 * k, q0 = p0 + 1, p1 = p0 + 2, q1 = p0 + 3;
    indices_.insert(indices_.end(), {p0, q0, q1, p0, q1, p1});
  }
}

void LineBatch::line(const Vec2& a, const Vec2& b, Rgba color) {
  vertices_.push_back(
      {static_cast<float>(a.x()), static_cast<float>(a.y()), {color.r, color.g, color.b, color.a}});
  vertices_.push_back(
      {static_cast<float>(b.x()), static_cast<float>(b.y()), {color.r, color.g, color.b, color.a}});
}

void LineBatch::draw() const {
  if (vertices_.empty()) return;
  glLineWidth(1.0f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vertices_[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &vertices_[0].rgba[0]);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices_.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void ShapeBatch::draw() const {
  if (indices_.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vertices_[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &vertices_[0].rgba[0]);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_.size()), GL_UNSIGNED_INT,
                 indices_.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void TexturedBatch::quad(double x0, double y0, double x1, double y1, double u0, double v0,
                         double u1, double v1, Rgba color) {
  auto f = [](double v) { return static_cast<float>(v); };
  const Vertex a{f(x0), f(y0), f(u0), f(v0), {color.r, color.g, color.b, color.a}};
  const Vertex b{f(x1), f(y0), f(u1), f(v0), {color.r, color.g, color.b, color.a}};
  const Vertex c{f(x1), f(y1), f(u1), f(v1), {color.r, color.g, color.b, color.a}};
  const Vertex d{f(x0), f(y1), f(u0), f(v1), {color.r, color.g, color.b, color.a}};
  vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void TexturedBatch::draw(GLuint texture) const {
  if (vertices_.empty()) return;
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vertices_[0].x);
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &vertices_[0].u);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &vertices_[0].rgba[0]);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_TEXTURE_2D);
}

}  // namespace wfsim::render

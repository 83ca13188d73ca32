#pragma once

// Textures that let one quad stand for a shape: llvmpipe pays per triangle and per pixel, so a
// robot is two textured quads rather than a hundred triangles, and a label one quad.

#include <string>
#include <vector>

#include "draw_batch.hpp"
#include "gl_texture.hpp"

namespace wfsim::render {

// A white disc with anti-aliased coverage (16 samples a pixel) in alpha.
class DiscSprite {
 public:
  explicit DiscSprite(double pixelRadius);
  // Queues a disc of `radius` pixels (its half-coverage edge exactly there).
  void disc(TexturedBatch& batch, const Vec2& center, double radius, Rgba color) const;
  GLuint texture() const { return texture_.id(); }

 private:
  static constexpr double kPad = 2.0;  // clear texels around the disc, so its fade is not cut
  int size_ = 0;
  double radius_ = 0.0;
  GlTexture texture_;
};

// Every label pre-drawn once, dark glyphs on a light halo, into one atlas.
class LabelAtlas {
 public:
  LabelAtlas(const std::vector<std::string>& labels, int scale);
  int width(int i) const { return entries_[i].w; }
  int height() const { return height_; }
  // Queues label i with its top-left corner (halo included) at (x, y).
  void label(TexturedBatch& batch, int i, int x, int y) const;
  GLuint texture() const { return texture_.id(); }

 private:
  struct Entry {
    int x = 0, y = 0, w = 0;
  };
  std::vector<Entry> entries_;
  int height_ = 0;
  int atlasW_ = 0, atlasH_ = 0;
  GlTexture texture_;
};

}  // namespace wfsim::render

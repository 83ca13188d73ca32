#pragma once

// Text drawn with GL from the built-in bitmap font: an alpha atlas of every glyph and of its
// one-pixel dilation (the halo), so a haloed character costs two quads.

#include <GL/gl.h>

#include <string>

#include "draw_batch.hpp"

namespace wfsim::render {

class GlTexture {
 public:
  GlTexture() { glGenTextures(1, &id_); }
  ~GlTexture() { glDeleteTextures(1, &id_); }
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

class TextPainter {
 public:
  TextPainter();  // needs the GL context current
  // Queues `text` with its top-left glyph corner at (x, y), `scale` pixels per font pixel. The
  // halo goes to its own batch (when given), drawn first, so no halo covers another label.
  void text(TexturedBatch& glyphs, TexturedBatch* halos, const std::string& text, int x, int y,
            int scale, Rgba color, Rgba halo = {}) const;
  GLuint texture() const { return atlas_.id(); }
  static int width(const std::string& text, int scale);

 private:
  GlTexture atlas_;
};

}  // namespace wfsim::render

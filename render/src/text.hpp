#pragma once

// Text drawn with GL from the built-in bitmap font: an alpha atlas of every glyph and of its
// one-pixel dilation (the halo), so a haloed character costs two quads.

#include <GL/gl.h>

#include <string>

#include "draw_batch.hpp"
#include "gl_texture.hpp"

namespace wfsim::render {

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

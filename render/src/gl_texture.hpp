#pragma once

#include <GL/gl.h>

namespace wfsim::render {

// One GL texture name, deleted with the object; the context must be current both times.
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

}  // namespace wfsim::render

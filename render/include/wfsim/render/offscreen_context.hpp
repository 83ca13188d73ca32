#pragma once

#include <cstdint>
#include <memory>

namespace wfsim::render {

// A headless OpenGL context (fixed-function, compatibility profile) with one RGBA8 colour buffer.
// The renderer talks only to this interface, so an EGL surfaceless context can replace OSMesa,
// which Mesa 25.1 dropped.
class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Makes this context the calling thread's current one (cheap when it already is).
  virtual void makeCurrent() = 0;
  // Waits for GL to finish (glFinish) and returns the frame, RGBA8, top row first; valid until
  // the next GL call.
  virtual const std::uint8_t* finishFrame() = 0;
};

// The OSMesa implementation. Throws ToolError when no context can be created.
std::unique_ptr<OffscreenContext> makeOffscreenContext(int width, int height);

}  // namespace wfsim::render

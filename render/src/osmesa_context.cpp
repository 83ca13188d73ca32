// The OSMesa implementation of OffscreenContext: Mesa's software rasteriser rendering into a
// buffer we own, so no display, GPU or system libGL is involved.

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <memory>
#include <string>
#include <vector>

#include "wfsim/errors.hpp"
#include "wfsim/render/offscreen_context.hpp"

namespace wfsim::render {
namespace {

struct OsMesaDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using OsMesaHandle = std::unique_ptr<osmesa_context, OsMesaDeleter>;

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
    context_.reset(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr));
    if (!context_) throw ToolError("OSMesa: cannot create an offscreen GL context");
    makeCurrent();
    // Row 0 of the buffer is the top of the picture, as in PNG and raw video.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }

  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == context_.get()) {
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
  }

  int width() const override { return width_; }
  int height() const override { return height_; }

  void makeCurrent() override {
    if (OSMesaGetCurrentContext() == context_.get()) return;
    if (!OSMesaMakeCurrent(context_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw ToolError("OSMesa: cannot bind a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " buffer");
    }
  }

  const std::uint8_t* finishFrame() override {
    glFinish();  // OSMesa copies the rendering into our buffer only when GL is done
    return buffer_.data();
  }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  OsMesaHandle context_;
};

}  // namespace

std::unique_ptr<OffscreenContext> makeOffscreenContext(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace wfsim::render

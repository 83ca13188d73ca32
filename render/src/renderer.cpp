#include "wfsim/render/renderer.hpp"

#include <GL/osmesa.h>

namespace wfsim::render {

bool osmesaAvailable() {
  return OSMesaGetCurrentContext() == nullptr || true;
}

}  // namespace wfsim::render

#include "wfsim/sim/simulator.hpp"

#include <box2d/box2d.h>

namespace wfsim::sim {

int box2dVersionMajor() {
  return b2_version.major;
}

}  // namespace wfsim::sim

// MovingAI .map reader: an accepted map is written and read back cell for cell.
#include <sstream>

#include "fuzz_util.hpp"
#include "wfsim/grid_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  fuzz::acceptOrRefuse([&] {
    std::istringstream in(fuzz::text(data, size));
    const GridMap map = parseMovingAiMap(in, "fuzz.map");
    std::ostringstream out;
    writeMovingAiMap(out, map);
    std::istringstream again(out.str());
    const GridMap back = parseMovingAiMap(again, "written.map");
    if (back.width() != map.width() || back.height() != map.height() ||
        back.blockedMask() != map.blockedMask()) {
      fuzz::roundTripBroken("the map", out.str());
    }
  });
  return 0;
}

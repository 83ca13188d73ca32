// MovingAI .scen reader, against a fixed 8x8 map: an accepted scenario round-trips through the
// scenario YAML writer.
#include "scenario_compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  fuzz::acceptOrRefuse([&] {
    const Scenario s =
        parseMovingAiScen(fuzz::text(data, size), "fuzz.scen", 0, [](const std::string&) {
          GridMap map(8, 8);
          for (int y = 1; y < 7; y += 2) map.setBlocked({3, y}, true);
          return map;
        });
    fuzz::scenarioRoundTrip(s);
  });
  return 0;
}

// Scenario YAML reader: an accepted scenario round-trips through writeScenarioYaml, and the
// agents' line reader agrees with yaml-cpp alone on every input and on what the writer makes of
// it (the same scenario, or the same message).
#include "scenario_compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  fuzz::lineReaderAgrees(fuzz::text(data, size), fuzz::readScenario, fuzz::shownScenario);
  fuzz::acceptOrRefuse(
      [&] { fuzz::scenarioRoundTrip(fuzz::readScenario(fuzz::text(data, size), false)); });
  return 0;
}

// Scenario YAML reader: an accepted scenario round-trips through writeScenarioYaml. Map files
// are looked up beside a folder that does not exist, so only inline maps load.
#include "scenario_compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  fuzz::acceptOrRefuse([&] {
    fuzz::scenarioRoundTrip(
        parseScenarioYaml(fuzz::text(data, size), "/nonexistent-wfsim-fuzz/s.yaml"));
  });
  return 0;
}

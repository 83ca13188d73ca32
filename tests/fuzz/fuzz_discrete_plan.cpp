// The discrete plan readers (the common text and lacam3's log), against a fixed 8x8 map: an
// accepted plan reads back the same through the common text, and through lacam3's log the same
// paths, each held at its last cell to the longest.
#include <algorithm>
#include <sstream>

#include "fuzz_util.hpp"
#include "wfsim/discrete_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  GridMap map(8, 8);
  for (int y = 1; y < 7; y += 2) map.setBlocked({3, y}, true);
  fuzz::acceptOrRefuse([&] {
    const DiscretePlan plan = parseDiscretePlan(fuzz::text(data, size), "fuzz.txt", map);
    std::ostringstream lines;
    writeAgentLines(lines, plan);
    if (parseDiscretePlan(lines.str(), "back.txt", map).paths != plan.paths) {
      fuzz::roundTripBroken("the common text", lines.str());
    }
    std::ostringstream log;
    writeLacamLog(log, plan, map, "fuzz.map", "fuzz", 0.0);
    const DiscretePlan padded = parseDiscretePlan(log.str(), "back.log", map);
    std::size_t longest = 0;
    for (const auto& p : plan.paths) longest = std::max(longest, p.size());
    bool same = padded.paths.size() == plan.paths.size();
    for (std::size_t a = 0; same && a < plan.paths.size(); ++a) {
      std::vector<Cell> expected = plan.paths[a];
      expected.resize(longest, plan.paths[a].back());
      same = padded.paths[a] == expected;
    }
    if (!same) fuzz::roundTripBroken("lacam3's log", log.str());
  });
  return 0;
}

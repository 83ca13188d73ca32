// LoRR tasks file reader, against a fixed 8x6 map: an accepted file has one task per line with
// at least one errand, every errand a free cell of the map.
#include "scenario_compare.hpp"
#include "wfsim/lorr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  GridMap map(8, 6);
  for (int x = 1; x < 7; x += 2) map.setBlocked({x, 2}, true);
  fuzz::acceptOrRefuse([&] {
    const std::vector<Task> tasks = parseLorrTasks(fuzz::text(data, size), "fuzz.tasks", map);
    if (tasks.empty()) __builtin_trap();
    for (const Task& t : tasks) {
      if (t.errands.empty()) __builtin_trap();
      for (const Cell& c : t.errands) {
        if (map.blocked(c)) __builtin_trap();
      }
    }
  });
  return 0;
}

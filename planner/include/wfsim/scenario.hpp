#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wfsim/grid_map.hpp"

namespace wfsim {

struct Agent {
  std::string name;
  Cell start;
  Cell goal;
  double radius = kDefaultRadius;
  double speed = kDefaultSpeed;
};

struct Scenario {
  // How the scenario names its map: a MovingAI file relative to the scenario, or empty when the
  // map is inline.
  std::string mapFile;
  GridMap map;
  std::vector<Agent> agents;
};

// Loads a scenario YAML (.yaml/.yml) or a MovingAI .scen (then agentLimit rows are taken; 0 = all).
// Throws InputError naming the file, line or field. The result has passed checkScenario.
Scenario loadScenario(const std::filesystem::path& path, int agentLimit = 0);
Scenario loadScenarioYaml(const std::filesystem::path& path);
Scenario loadMovingAiScen(const std::filesystem::path& path, int agentLimit);

// Rejects starts or goals out of bounds or blocked, duplicates, and endpoints closer than the sum
// of the two radii. `where` prefixes each message.
void checkScenario(const Scenario& scenario, const std::string& where);

// Writes the YAML form; the map is referenced by mapFile when set, inline otherwise.
void writeScenarioYaml(std::ostream& out, const Scenario& scenario);

}  // namespace wfsim

#pragma once

#include <filesystem>
#include <functional>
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

// A pickup-and-delivery task of a lifelong (MAPD) scenario: released at `release`, carried from
// the pickup cell to the delivery cell by one robot.
struct Task {
  std::string name;
  double release = 0.0;
  Cell pickup;
  Cell delivery;
};

struct Scenario {
  // How the scenario names its map: a MovingAI file relative to the scenario, or empty when the
  // map is inline.
  std::string mapFile;
  GridMap map;
  std::vector<Agent> agents;
  // Lifelong (MAPD) scenarios: the key `tasks` is present (even empty). Their agents' goals are
  // their starts; `parking` holds the non-task endpoints (the starts when the file names none).
  bool lifelong = false;
  std::vector<Task> tasks;
  std::vector<Cell> parking;
};

// Loads a scenario YAML (.yaml/.yml) or a MovingAI .scen (then agentLimit rows are taken; 0 = all).
// Throws InputError naming the file, line or field. The result has passed checkScenario.
// mapOverride, when set, replaces a .scen's map column (taken relative to the .scen otherwise).
Scenario loadScenario(const std::filesystem::path& path, int agentLimit = 0,
                      const std::filesystem::path& mapOverride = {});
Scenario loadScenarioYaml(const std::filesystem::path& path);
// The same from the text of a scenario YAML; a map file is taken relative to path.
Scenario parseScenarioYaml(const std::string& yamlText, const std::filesystem::path& path);

// The speeds the model supports: any path on the largest map then takes a finite, exactly
// representable time far from overflowing.
inline constexpr double kMinSpeed = 1e-6;
inline constexpr double kMaxSpeed = 1e6;
Scenario loadMovingAiScen(const std::filesystem::path& path, int agentLimit,
                          const std::filesystem::path& mapOverride = {});
// The same from the text of a .scen; loadMap turns its map column into the map.
Scenario parseMovingAiScen(const std::string& text, const std::string& file, int agentLimit,
                           const std::function<GridMap(const std::string&)>& loadMap);

// Writes a MovingAI .scen of a one-shot scenario: `version 1`, then a row per agent (bucket, the
// map column `mapColumn`, width, height, start, goal, and its 4-connected shortest-path length, the
// bucket being that length over 4). Throws InputError naming `where` for a lifelong scenario,
// radii or speeds other than the defaults, or a goal that cannot be reached: a .scen holds none.
void writeMovingAiScen(std::ostream& out, const Scenario& scenario, const std::string& mapColumn,
                       const std::string& where);

// Rejects starts or goals out of bounds or blocked, duplicates, and endpoints closer than the sum
// of the two radii. `where` prefixes each message.
void checkScenario(const Scenario& scenario, const std::string& where);

// Rejects tasks out of bounds or on blocked cells, pickups equal to their delivery, task endpoints
// that are parking endpoints, negative or non-finite releases, starts that are no parking
// endpoint and fewer parking endpoints than robots. `where` prefixes each message.
void checkTasks(const Scenario& scenario, const std::string& where);

// Writes the YAML form; the map is referenced by mapFile when set, inline otherwise.
void writeScenarioYaml(std::ostream& out, const Scenario& scenario);

}  // namespace wfsim

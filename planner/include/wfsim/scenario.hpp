#pragma once

#include <filesystem>
#include <functional>
#include <optional>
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

// A task of a lifelong scenario: released at `release`, its errands visited in order by one
// robot. A pickup-and-delivery task has two (pickup, then delivery); a LoRR task one or more.
struct Task {
  std::string name;
  double release = 0.0;
  std::vector<Cell> errands;

  Cell pickup() const { return errands.front(); }
  Cell delivery() const { return errands.back(); }
};

// The delay model of a LoRR 2026 problem (`delayConfig`), kept for the closed-loop execution.
struct LorrDelays {
  long long seed = 0;
  int minDelay = 0;
  int maxDelay = 0;
  std::string eventModel;  // bernoulli | poisson
  double pDelay = 0.0;
  std::string durationModel;  // uniform | gaussian
  double gaussMeanRatio = 0.0;
  double gaussStdRatio = 0.0;
};

// What a League of Robot Runners problem says beyond robots and tasks.
struct LorrSettings {
  std::string version;  // as written ("2024 LoRR"); empty in 2023 problems
  int edition = 2024;   // 2023, 2024 or 2026
  // 2024+: numTasksReveal x teamSize tasks are revealed at once, a new one as one finishes (in
  // file order, the file read again from its start when it runs out). 2023: per robot.
  double numTasksReveal = 1.0;
  std::string taskAssignmentStrategy;   // 2023: greedy | roundrobin | roundrobin-fixed
  int agentCounter = 0;                 // 2026: ticks per action (0: absent)
  double agentSize = 0.0;               // 2026: square footprint side (0: absent)
  std::optional<LorrDelays> delays;     // 2026 delayConfig
  std::string agentFile, taskFile;      // as the problem names them
  int revealCount(int teamSize) const;  // tasks kept revealed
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
  // A LoRR problem: tasks are revealed as its settings say, not by their release times.
  std::optional<LorrSettings> lorr;
};

// Loads a scenario YAML (.yaml/.yml), a LoRR problem (.json, loadLorrProblem) or a MovingAI .scen
// (then agentLimit rows are taken; 0 = all).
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

#pragma once

// Box2D execution of a plan: one dynamic disc body per robot tracks its trajectory; contacts
// deeper than the tolerance are recorded.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::sim {

enum class Mode { kDetect, kPhysical };

struct Delay {
  int agent = -1;  // scenario index
  double at = 0.0;
  double duration = 0.0;
};

struct Slowdown {
  double probability = 0.0;
  double factor = 1.0;
  std::uint64_t seed = 1;
};

struct SimOptions {
  double hz = 240.0;
  Mode mode = Mode::kDetect;
  double tolerance = 1e-4;
  std::vector<Delay> delays;
  std::optional<Slowdown> slowdown;
};

struct ContactRecord {
  double start = 0.0;
  double end = 0.0;
  int a = -1;
  int b = -1;        // -1: a wall
  Cell wallCell{};   // when b == -1
  Vec2 position = Vec2::Zero();
  double maxDepth = 0.0;
};

struct SimResult {
  int robotContacts = 0;
  int wallContacts = 0;
  std::vector<ContactRecord> contacts;
  double maxTrackingError = 0.0;
  double simulatedTime = 0.0;
  double wallTime = 0.0;
  long long steps = 0;
  double realTimeFactor = 0.0;
  int disagreements = 0;  // steps where the exact swept test and Box2D differ
};

// The schedule must be in scenario order (matchScheduleToScenario).
SimResult simulate(const Scenario& scenario, const Plan& plan, const SimOptions& options);

void writeSimResultFile(const std::filesystem::path& path, const SimResult& result,
                        const Scenario& scenario);
SimResult readSimResultFile(const std::filesystem::path& path, const Scenario& scenario);

}  // namespace wfsim::sim

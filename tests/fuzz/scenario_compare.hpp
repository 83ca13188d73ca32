#pragma once

#include <sstream>

#include "fuzz_util.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::fuzz {

// Writes the scenario with its map inline, reads it back and compares field by field.
inline void scenarioRoundTrip(Scenario s) {
  s.mapFile.clear();
  std::ostringstream out;
  writeScenarioYaml(out, s);
  Scenario back;
  try {
    back = parseScenarioYaml(out.str(), "written.yaml");
  } catch (const InputError& e) {
    roundTripBroken(std::string("the written scenario is refused: ") + e.what(), out.str());
  }
  if (back.map.width() != s.map.width() || back.map.height() != s.map.height() ||
      back.map.blockedMask() != s.map.blockedMask()) {
    roundTripBroken("the map", out.str());
  }
  if (back.agents.size() != s.agents.size()) roundTripBroken("the agent count", out.str());
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const Agent& a = s.agents[i];
    const Agent& b = back.agents[i];
    if (a.name != b.name || a.start != b.start || a.goal != b.goal || a.radius != b.radius ||
        a.speed != b.speed) {
      roundTripBroken("agent " + std::to_string(i) + " '" + a.name + "'", out.str());
    }
  }
  // A lifelong scenario's tasks and parking endpoints.
  if (back.lifelong != s.lifelong) roundTripBroken("the lifelong flag", out.str());
  if (back.parking != s.parking) roundTripBroken("the parking endpoints", out.str());
  if (back.tasks.size() != s.tasks.size()) roundTripBroken("the task count", out.str());
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const Task& a = s.tasks[i];
    const Task& b = back.tasks[i];
    if (a.name != b.name || a.release != b.release || a.pickup != b.pickup ||
        a.delivery != b.delivery) {
      roundTripBroken("task " + std::to_string(i) + " '" + a.name + "'", out.str());
    }
  }
}

}  // namespace wfsim::fuzz

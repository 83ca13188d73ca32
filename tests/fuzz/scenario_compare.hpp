#pragma once

#include <sstream>

#include "fuzz_util.hpp"
#include "io/schedule_lines.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::fuzz {

// A scenario YAML text read with the agents' line reader, or by yaml-cpp alone. Map files are
// looked up beside a folder that does not exist, so only inline maps load.
inline Scenario readScenario(const std::string& text, bool treeOnly) {
  const char* const path = "/nonexistent-wfsim-fuzz/s.yaml";
  return treeOnly ? parseScenarioYamlTree(text, path) : parseScenarioYaml(text, path);
}

// The scenario as written, with each agent's exact radius and speed.
inline std::string shownScenario(const Scenario& s) {
  std::ostringstream out;
  out.precision(17);
  for (const Agent& a : s.agents) out << a.name << " " << a.radius << " " << a.speed << "\n";
  writeScenarioYaml(out, s);
  return out.str();
}

// Writes the scenario with its map inline, reads it back (the line reader agreeing with yaml-cpp
// on the text) and compares field by field.
inline void scenarioRoundTrip(Scenario s) {
  s.mapFile.clear();
  std::ostringstream out;
  writeScenarioYaml(out, s);
  lineReaderAgrees(out.str(), readScenario, shownScenario);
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
    if (a.name != b.name || a.release != b.release || a.errands != b.errands) {
      roundTripBroken("task " + std::to_string(i) + " '" + a.name + "'", out.str());
    }
  }
}

}  // namespace wfsim::fuzz

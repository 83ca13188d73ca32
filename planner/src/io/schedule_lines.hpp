#pragma once

// The waypoint lines of a plan's schedule, as writePlanYaml writes them, read without yaml-cpp:
// building its node tree for the tens of thousands of waypoints of a large plan took most of
// `validate`'s time. Everything else in the file still goes through yaml-cpp.

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

struct ScheduleLines {
  // The text with every waypoint line read here emptied (so every other line keeps its number),
  // for yaml-cpp, to which each agent of the schedule is then a key with no value.
  std::string rest;
  // The waypoints under the agent key on each (0-based) line.
  std::unordered_map<int, std::vector<Waypoint>> byKeyLine;
};

// Nothing when the schedule is not exactly in the writer's form (any other spelling, a comment,
// a number the writer would not write): then the whole text is for yaml-cpp.
std::optional<ScheduleLines> splitScheduleLines(const std::string& text);

// The plan as yaml-cpp alone reads it, which parsePlanYaml falls back to for any other text and for
// every refused one (so that its messages are the same): the fuzz target compares the two.
Plan parsePlanYamlTree(const std::string& yamlText, const std::string& file);

}  // namespace wfsim

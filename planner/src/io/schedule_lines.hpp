#pragma once

// Lines in exactly the writers' form, read without yaml-cpp: the waypoint lines of a plan's
// schedule and the agent lines of a scenario. Building yaml-cpp's node tree for the tens of
// thousands of waypoints of a large plan took most of `validate`'s time, and for the agents of a
// large scenario a sixth of `plan`'s. Everything else in a file still goes through yaml-cpp, and
// any text the line readers do not take, or whose reading is refused, is read by yaml-cpp alone,
// so that its messages are the tree's own.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

// A number in the writers' spelling (-?D+(.D+)?(e[+-]?D+)?), finite and not subnormal, so that
// yaml-cpp would read the same double from it; nothing for any other text.
std::optional<double> writtenNumber(std::string_view s);

// What a section's line reader makes of one of its lines: kept for yaml-cpp, cut (read by the
// line reader) or not in the writer's form.
enum class SectionLine { kKeep, kCut, kForeign };

// The text with every line that take(lineNo, line) cuts from the section under the column-0
// line `header` emptied (so every other line keeps its number; lineNo is 0-based). Nothing when
// a line of the section is foreign or the header comes twice.
std::optional<std::string> cutSectionLines(
    const std::string& text, std::string_view header,
    const std::function<SectionLine(int, std::string_view)>& take);

// A text's reading by its line reader when that gives one (fast() may return nothing or throw
// InputError), else by yaml-cpp alone (tree()).
template <class T, class Fast, class Tree>
T readLinesOrTree(Fast fast, Tree tree) {
  try {
    if (std::optional<T> value = fast()) return std::move(*value);
  } catch (const InputError&) {
    // Refused: the whole text is read by the tree, so that the message is the tree's own.
  }
  return tree();
}

struct ScheduleLines {
  // The text with every waypoint line read here emptied, for yaml-cpp, to which each agent of the
  // schedule is then a key with no value.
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

// One line "  - {name: NAME, start: [X, Y], goal: [X, Y]}" of a scenario's agents, with
// ", radius: R" and ", speed: S" before the brace when written, NAME as the writer leaves it
// unquoted.
struct AgentLine {
  std::string name;
  Cell start, goal;
  std::optional<double> radius, speed;
};

struct AgentLines {
  std::string rest;     // the text with the agent lines emptied: 'agents' has no value there
  int headerLine = -1;  // the (0-based) line of "agents:"
  std::vector<AgentLine> agents;
};

// Nothing when the agents are not exactly in the writer's form (or there are none).
std::optional<AgentLines> splitAgentLines(const std::string& text);

// The scenario as yaml-cpp alone reads it (parseScenarioYaml's fallback, as parsePlanYamlTree).
Scenario parseScenarioYamlTree(const std::string& yamlText, const std::filesystem::path& path);

}  // namespace wfsim

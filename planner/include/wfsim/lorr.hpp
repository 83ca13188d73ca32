#pragma once

// The League of Robot Runners (LoRR) problem files, read as the start kit writes them
// (MAPF-Competition/Start-Kit, Input_Output_Format.md): the problem JSON of the 2023, 2024 and
// 2026 editions, its MovingAI map with the `E` and `S` symbols, and the agents and tasks files
// with every cell written as `row * width + col`.

#include <filesystem>
#include <string>
#include <vector>

#include "wfsim/scenario.hpp"

namespace wfsim {

// The problem JSON with the files it names (relative to it): a lifelong scenario whose first
// teamSize robots start where the agents file says, one task per line of the tasks file (named
// "task<line>", its errands in order, released at 0) and `lorr` set. Throws InputError naming
// the file and line for malformed JSON, a missing file or key, a cell out of range or blocked,
// an empty errand list or two robots on one cell.
Scenario loadLorrProblem(const std::filesystem::path& path);

// The same for a problem JSON given as text; the files it names are taken relative to `path`.
Scenario parseLorrProblem(const std::string& jsonText, const std::filesystem::path& path);

// The tasks of a LoRR tasks file's text (`file` names it in messages), their locations checked
// against the map.
std::vector<Task> parseLorrTasks(const std::string& text, const std::string& file,
                                 const GridMap& map);

// A LoRR location (row * width + col) from a cell, and back.
inline long long lorrLocation(const GridMap& map, Cell c) {
  return static_cast<long long>(c.y) * map.width() + c.x;
}

}  // namespace wfsim

#pragma once

#include <stdexcept>
#include <string>

namespace wfsim {

// Process exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitPlanningFailed = 1,
  kExitBadInput = 2,
  kExitConflict = 3,
  kExitTimeLimit = 4,
  kExitMissingTool = 5,
  kExitMemoryLimit = 6,
  // A simulation ended before every robot reached its goal (ordered execution: the holds
  // deadlocked, or the step limit); its result and executed plan are still written.
  kExitUnfinished = 7,
};

// Malformed or impossible input. what() is one line: "<where>: <problem>".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& problem)
      : std::runtime_error(where.empty() ? problem : where + ": " + problem) {}
};

// A tool or library the command relies on failed, not its input: ffmpeg missing (kExitMissingTool)
// or failing, no OSMesa context, the YAML emitter. Planners never throw it: a planner that fails
// returns its status.
class ToolError : public std::runtime_error {
 public:
  explicit ToolError(const std::string& problem, int exitCode = kExitPlanningFailed)
      : std::runtime_error(problem), exitCode_(exitCode) {}
  int exitCode() const { return exitCode_; }

 private:
  int exitCode_;
};

}  // namespace wfsim

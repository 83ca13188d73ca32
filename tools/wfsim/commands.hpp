#pragma once

// Each subcommand lives in its own cmd_*.cpp and registers itself here; main() runs the one the
// user named.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace wfsim::cli {

using Runner = std::function<int()>;

struct Registry {
  std::vector<std::pair<CLI::App*, Runner>> commands;
  void add(CLI::App* app, Runner run) { commands.emplace_back(app, std::move(run)); }
};

void addGenerateCommand(CLI::App& app, Registry& registry);
void addCheckWfiCommand(CLI::App& app, Registry& registry);
void addValidateCommand(CLI::App& app, Registry& registry);
void addPlanCommand(CLI::App& app, Registry& registry);
void addSimulateCommand(CLI::App& app, Registry& registry);
void addRenderCommand(CLI::App& app, Registry& registry);
void addViewCommand(CLI::App& app, Registry& registry);
void addBenchCommand(CLI::App& app, Registry& registry);
void addDemoCommand(CLI::App& app, Registry& registry);
void addLifelongCommand(CLI::App& app, Registry& registry);
void addConvertCommand(CLI::App& app, Registry& registry);

// The project's source folder (build/generated/source_dir.cpp), for the shipped scenarios.
const char* sourceDir();

// True when standard error is a terminal (progress bars are drawn only then).
bool stderrIsTerminal();

}  // namespace wfsim::cli

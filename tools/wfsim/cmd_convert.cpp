// wfsim convert: plans between wfsim and the discrete formats of other MAPF tools (the common
// `Agent i: (row,col)->...` text, lacam3's log that mapf-visualizer reads).

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "wfsim/discrete_plan.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/plan.hpp"

namespace wfsim::cli {

namespace {

bool isPlanYaml(const std::filesystem::path& p) {
  return p.extension() == ".yaml" || p.extension() == ".yml";
}

// The map file named relative to the folder a file is written in.
std::string mapRelativeTo(const std::string& map, const std::string& written) {
  const auto dir = std::filesystem::absolute(written).parent_path();
  return std::filesystem::relative(std::filesystem::absolute(map), dir).generic_string();
}

}  // namespace

void addConvertCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string input;
    std::string output;
    std::string to;
    std::string map;
    std::string scenario;
    std::string scenarioOut;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "convert",
      "Convert a plan between wfsim's plan YAML and other MAPF tools' discrete plans: the common "
      "text 'Agent i: (row,col)->...' (one cell a time step) and lacam3's log (mapf-visualizer)");
  sub->add_option("input", opt->input,
                  "A wfsim plan (.yaml), or a discrete plan in the common text or lacam3's log")
      ->required();
  sub->add_option("-o,--output", opt->output, "File to write")->required();
  sub->add_option("--to", opt->to,
                  "Format to write: text (the common text), lacam (lacam3's log) or wfsim (a plan "
                  "YAML) (default: text for a wfsim plan, wfsim for a discrete one)")
      ->check(CLI::IsMember({"text", "lacam", "wfsim"}));
  sub->add_option("--map", opt->map,
                  "MovingAI map of a discrete plan (required for one; for a wfsim plan it replaces "
                  "its scenario's map)");
  sub->add_option("--scenario", opt->scenario,
                  "A wfsim plan's scenario, for lacam3's log (default: the one the plan records)");
  sub->add_option("--scenario-out", opt->scenarioOut,
                  "A discrete plan's scenario to write: agent<i> from its first cell to its last, "
                  "radius sqrt(2)/4");
  registry.add(sub, [opt] {
    (void)outputTarget(opt->output);  // refused before reading anything
    if (!opt->scenarioOut.empty()) (void)outputTarget(opt->scenarioOut);
    std::ostringstream text;
    if (isPlanYaml(opt->input)) {
      const std::string to = opt->to.empty() ? "text" : opt->to;
      if (to == "wfsim") throw InputError("--to", "the input is a wfsim plan already");
      if (!opt->scenarioOut.empty()) {
        throw InputError("--scenario-out", "applies to a discrete plan; this is a wfsim plan");
      }
      Plan plan = readPlanFile(opt->input);
      // The map: given, or the scenario's; lacam3's log needs it (its bounds, its name).
      std::optional<Scenario> scenario;
      const std::string scenarioPath = opt->scenario.empty() ? plan.source.scenario : opt->scenario;
      if (opt->map.empty() && (to == "lacam" || !opt->scenario.empty())) {
        if (scenarioPath.empty()) {
          throw InputError(opt->input, "records no scenario: give --scenario or --map");
        }
        scenario = loadScenario(scenarioPath, plan.source.agents);
        matchScheduleToScenario(plan, *scenario, opt->input);
      }
      std::optional<GridMap> map;
      std::string mapName;
      if (!opt->map.empty()) {
        map = loadMovingAiMap(opt->map);
        mapName = std::filesystem::path(opt->map).filename().string();
      } else if (scenario) {
        map = scenario->map;
        mapName = std::filesystem::path(scenario->mapFile).filename().string();
      }
      const DiscretePlan cells = discretePlanOf(plan, map ? &*map : nullptr, opt->input);
      if (to == "text") {
        writeAgentLines(text, cells);
      } else {
        const auto* algo = plan.stats.find("algorithm");
        writeLacamLog(text, cells, *map, mapName,
                      algo ? "wfsim-" + std::get<std::string>(*algo) : "wfsim",
                      1e3 * plan.stats.number("runtime"));
      }
      writeOutputFile(opt->output, text.str());
      std::cout << "wrote " << opt->output << ": " << cells.paths.size() << " agents, "
                << (to == "text" ? "the common text" : "lacam3's log") << "\n";
      return static_cast<int>(kExitOk);
    }
    if (opt->map.empty()) throw InputError("--map", "a discrete plan needs its map");
    if (!opt->scenario.empty()) {
      throw InputError("--scenario", "applies to a wfsim plan; a discrete plan makes its own");
    }
    const std::string to = opt->to.empty() ? "wfsim" : opt->to;
    if (!opt->scenarioOut.empty() &&
        std::filesystem::absolute(opt->scenarioOut) == std::filesystem::absolute(opt->output)) {
      throw InputError("--scenario-out", "names the same file as -o");
    }
    const GridMap map = loadMovingAiMap(opt->map);
    const DiscretePlan cells = readDiscretePlanFile(opt->input, map);
    const std::string mapFile =
        opt->scenarioOut.empty() ? opt->map : mapRelativeTo(opt->map, opt->scenarioOut);
    const Scenario s = scenarioOfDiscretePlan(cells, map, mapFile);
    if (to == "wfsim") {
      Plan plan = planOfDiscretePlan(cells, s);
      plan.source = {opt->scenarioOut, static_cast<int>(s.agents.size())};
      plan.stats.set("imported_from", opt->input);
      std::ostringstream planText;
      writePlanYaml(planText, plan);
      if (!opt->scenarioOut.empty()) {
        std::ostringstream scenarioText;
        writeScenarioYaml(scenarioText, s);
        writeOutputFile(opt->scenarioOut, scenarioText.str());
      }
      writeOutputFile(opt->output, planText.str());
      std::cout << "wrote " << opt->output << ": " << s.agents.size() << " agents, flowtime "
                << plan.stats.number("flowtime") << ", makespan " << plan.stats.number("makespan")
                << (opt->scenarioOut.empty() ? "" : "; scenario " + opt->scenarioOut) << "\n";
      return static_cast<int>(kExitOk);
    }
    if (!opt->scenarioOut.empty()) {
      throw InputError("--scenario-out", "applies when writing a wfsim plan (--to wfsim)");
    }
    if (to == "text") {
      writeAgentLines(text, cells);
    } else {
      writeLacamLog(text, cells, map, std::filesystem::path(opt->map).filename().string(),
                    "imported", 0.0);
    }
    writeOutputFile(opt->output, text.str());
    std::cout << "wrote " << opt->output << ": " << cells.paths.size() << " agents\n";
    return static_cast<int>(kExitOk);
  });
}

}  // namespace wfsim::cli

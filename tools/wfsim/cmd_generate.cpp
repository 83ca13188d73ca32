#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "flag_rules.hpp"
#include "inputs.hpp"
#include "wfsim/endpoint_map.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::cli {

void addGenerateCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string map;
    int agents = 0;
    std::uint64_t seed = 1;
    std::string layout = "random";
    std::string output;
    int tasks = -1;  // lifelong: the number of tasks (none: a one-shot scenario)
    double taskRate = 1.0;
    int parking = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("generate", "Write a well-formed scenario drawn at random");
  sub->add_option("--map", opt->map,
                  "MovingAI .map file (lifelong: also pibt2's .map.pd or RHCR's Kiva map, whose "
                  "marked endpoints are taken)")
      ->required();
  sub->add_option("--agents", opt->agents, "Number of agents")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  sub->add_option("--layout", opt->layout,
                  "One-shot: random, or warehouse (starts at the margins, goals beside shelves)")
      ->check(CLI::IsMember({"random", "warehouse"}))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output,
                  "Scenario to write: YAML, or a MovingAI .scen when it ends in .scen (its map "
                  "column names the map relative to it) (default: YAML to standard output)");
  sub->add_option("--tasks", opt->tasks,
                  "Lifelong: this many pickup-and-delivery tasks (task endpoints beside the "
                  "shelves, parking endpoints at the margins, robots starting on them)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--task-rate", opt->taskRate,
                  "Lifelong (--tasks): tasks released per time unit (a Poisson stream)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--parking", opt->parking,
                  "Lifelong (--tasks): parking endpoints (default and at least: --agents)")
      ->check(CLI::NonNegativeNumber);
  registry.add(sub, [opt, sub] {
    if (opt->tasks >= 0) {
      refuseGiven(*sub, {"--layout"},
                  "applies to a one-shot scenario; a lifelong one (--tasks) puts its task "
                  "endpoints beside the shelves and its parking at the margins");
    } else {
      refuseGiven(*sub, {"--task-rate", "--parking"}, "applies to a lifelong scenario (--tasks N)");
    }
    // A map that marks its endpoints (pibt2's .map.pd, RHCR's Kiva map) gives them; the
    // scenario then holds its grid inline.
    const std::optional<EndpointMap> marked = loadEndpointMap(opt->map);
    if (marked && opt->tasks < 0) {
      throw InputError(opt->map,
                       "is a " + marked->format + ": it is for lifelong scenarios (--tasks)");
    }
    const GridMap map = marked ? marked->map : loadMovingAiMap(opt->map);
    std::filesystem::path mapRef = std::filesystem::path(opt->map).filename();
    if (!opt->output.empty() && outputTarget(opt->output).kind == OutputKind::kFile) {
      // Name the map relative to where the scenario is written.
      const auto outDir = std::filesystem::absolute(opt->output).parent_path();
      mapRef = std::filesystem::relative(std::filesystem::absolute(opt->map), outDir);
    }
    const bool lifelong = opt->tasks >= 0;
    const Scenario s =
        marked ? generateLifelong(*marked, "", opt->agents, opt->parking, opt->tasks, opt->taskRate,
                                  opt->seed)
        : lifelong
            ? generateLifelong(map, mapRef.string(), opt->agents, opt->parking, opt->tasks,
                               opt->taskRate, opt->seed)
            : generateWellFormed(map, mapRef.string(), opt->agents, opt->seed,
                                 opt->layout == "warehouse" ? Layout::kWarehouse : Layout::kRandom);
    std::ostringstream text;
    if (std::filesystem::path(opt->output).extension() == ".scen") {
      writeMovingAiScen(text, s, mapRef.generic_string(), opt->output);
      writeOutputFile(opt->output, text.str());
      return kExitOk;
    }
    text << "# wfsim generate --map " << opt->map << " --agents " << opt->agents << " --seed "
         << opt->seed;
    if (lifelong) {
      text << " --tasks " << opt->tasks << " --task-rate " << opt->taskRate;
      if (opt->parking > 0) text << " --parking " << opt->parking;
      text << "\n";
    } else {
      text << " --layout " << opt->layout << "\n";
    }
    writeScenarioYaml(text, s);
    if (opt->output.empty()) {
      std::cout << text.str();
    } else {
      writeOutputFile(opt->output, text.str());
    }
    return kExitOk;
  });
}

void addCheckWfiCommand(CLI::App& app, Registry& registry) {
  auto input = std::make_shared<InputOptions>();
  CLI::App* sub =
      app.add_subcommand("check-wfi", "Say whether a scenario is a well-formed infrastructure");
  addInputOptions(sub, *input, false);
  registry.add(sub, [input] {
    const Scenario s = loadInputScenario(*input);
    const WellFormedReport r = checkWellFormed(s);
    if (r.wellFormed) {
      std::cout << input->scenario << ": well-formed";
      if (s.lifelong) {
        std::cout << " MAPD (" << s.agents.size() << " robots, " << s.parking.size()
                  << " parking endpoints, " << s.tasks.size() << " tasks)\n";
      } else {
        std::cout << " (" << s.agents.size() << " agents)\n";
      }
      return kExitOk;
    }
    std::cout << input->scenario << ": not well-formed" << (s.lifelong ? " MAPD: " : ": ")
              << r.problem << "\n";
    return kExitPlanningFailed;
  });
}

}  // namespace wfsim::cli

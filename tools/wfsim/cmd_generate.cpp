#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "wfsim/errors.hpp"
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
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("generate", "Write a well-formed scenario drawn at random");
  sub->add_option("--map", opt->map, "MovingAI .map file")->required();
  sub->add_option("--agents", opt->agents, "Number of agents")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", opt->seed, "Random seed");
  sub->add_option("--layout", opt->layout,
                  "random, or warehouse (starts at the margins, goals beside shelves)")
      ->check(CLI::IsMember({"random", "warehouse"}));
  sub->add_option("-o,--output", opt->output, "Scenario YAML to write (default: standard output)");
  registry.add(sub, [opt] {
    const GridMap map = loadMovingAiMap(opt->map);
    std::filesystem::path mapRef = std::filesystem::path(opt->map).filename();
    if (!opt->output.empty()) {
      // Name the map relative to where the scenario is written.
      const auto outDir = std::filesystem::absolute(opt->output).parent_path();
      mapRef = std::filesystem::relative(std::filesystem::absolute(opt->map), outDir);
    }
    const Scenario s =
        generateWellFormed(map, mapRef.string(), opt->agents, opt->seed,
                           opt->layout == "warehouse" ? Layout::kWarehouse : Layout::kRandom);
    std::ostringstream text;
    text << "# wfsim generate --map " << opt->map << " --agents " << opt->agents << " --seed "
         << opt->seed << " --layout " << opt->layout << "\n";
    writeScenarioYaml(text, s);
    if (opt->output.empty()) {
      std::cout << text.str();
    } else {
      writeFileAtomically(opt->output, text.str());
    }
    return kExitOk;
  });
}

void addCheckWfiCommand(CLI::App& app, Registry& registry) {
  auto scenario = std::make_shared<std::string>();
  CLI::App* sub =
      app.add_subcommand("check-wfi", "Say whether a scenario is a well-formed infrastructure");
  sub->add_option("scenario", *scenario, "Scenario YAML or .scen")->required();
  registry.add(sub, [scenario] {
    const Scenario s = loadScenario(*scenario);
    const WellFormedReport r = checkWellFormed(s);
    if (r.wellFormed) {
      std::cout << *scenario << ": well-formed (" << s.agents.size() << " agents)\n";
      return kExitOk;
    }
    std::cout << *scenario << ": not well-formed: " << r.problem << "\n";
    return kExitPlanningFailed;
  });
}

}  // namespace wfsim::cli

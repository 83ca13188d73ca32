#include <iostream>

#include "commands.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"

namespace wfsim::cli {

void addPlanCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string scenario;
    std::string algo = "aa-repair";
    std::string output;
    int agents = 0;
    PlannerOptions planner;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plan", "Plan collision-free trajectories for a scenario");
  sub->add_option("scenario", opt->scenario, "Scenario YAML or .scen")->required();
  sub->add_option("--algo", opt->algo, "Algorithm")->check(CLI::IsMember(plannerNames()));
  sub->add_option("-o,--output", opt->output, "Plan YAML to write (default: print the statistics)");
  sub->add_option("--agents", opt->agents,
                  "Take only the first N agents (required for .scen rows)");
  sub->add_option("--delta", opt->planner.delta, "Repair: wait increment")
      ->check(CLI::PositiveNumber);
  sub->add_option("--order", opt->planner.order, "Priority order")
      ->check(CLI::IsMember({"fifo", "shortest-first", "longest-first", "random"}));
  sub->add_option("--seed", opt->planner.seed, "Seed for --order random and --reschedule random");
  sub->add_option("--time-limit", opt->planner.timeLimit, "Seconds")->check(CLI::PositiveNumber);
  sub->add_option("--w", opt->planner.w, "ECBS suboptimality factor")
      ->check(CLI::Range(1.0, 100.0));
  sub->add_option("--reschedule", opt->planner.reschedule, "SIPP re-prioritisation on failure")
      ->check(CLI::IsMember({"none", "rule-based", "random"}));
  registry.add(sub, [opt] {
    const Scenario s = loadScenario(opt->scenario, opt->agents);
    auto planner = makePlanner(opt->algo);
    const Plan plan = planner->solve(s, opt->planner);
    const StatValue* solved = plan.stats.find("solved");
    const bool ok = solved && std::get<bool>(*solved);
    if (!opt->output.empty() && ok) writePlanFile(opt->output, plan);
    if (!ok) {
      const StatValue* msg = plan.stats.find("message");
      std::cerr << "wfsim: " << opt->scenario << ": " << opt->algo
                << " failed: " << (msg ? std::get<std::string>(*msg) : "no plan") << "\n";
      const StatValue* limit = plan.stats.find("time_limit_hit");
      return limit && std::get<bool>(*limit) ? kExitTimeLimit : kExitPlanningFailed;
    }
    Plan summary;
    summary.stats = plan.stats;
    std::cout << "statistics:\n";
    for (const auto& [key, value] : plan.stats.items()) {
      std::cout << "  " << key << ": ";
      std::visit([](const auto& v) { std::cout << std::boolalpha << v; }, value);
      std::cout << "\n";
    }
    return kExitOk;
  });
}

}  // namespace wfsim::cli

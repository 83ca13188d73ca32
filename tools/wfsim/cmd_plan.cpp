#include <iostream>

#include "commands.hpp"
#include "inputs.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"

namespace wfsim::cli {

// plan's --time-limit when none is given: long enough for every shipped benchmark, short enough
// that an unsolvable instance ends.
constexpr double kDefaultPlanTimeLimit = 60.0;

void addPlanCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string algo = "aa-repair";
    std::string output;
    double timeLimit = kDefaultPlanTimeLimit;
    double memoryLimitMib = 2048;
    PlannerOptions planner;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plan", "Plan collision-free trajectories for a scenario");
  addInputOptions(sub, opt->input, false);
  sub->add_option("--algo", opt->algo, "Algorithm")
      ->check(CLI::IsMember(plannerNames()))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Plan YAML to write (default: print the statistics)");
  sub->add_option("--delta", opt->planner.delta, "Repair: wait increment")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--order", opt->planner.order, "Priority order")
      ->check(CLI::IsMember({"fifo", "shortest-first", "longest-first", "random"}))
      ->capture_default_str();
  sub->add_option("--seed", opt->planner.seed, "Seed for --order random and --reschedule random")
      ->capture_default_str();
  sub->add_option("--time-limit", opt->timeLimit,
                  "Seconds of planning, set-up and statistics included; 0 or inf for none")
      ->check(CLI::Validator(
          [](std::string& v) {
            double x = -1;
            try {
              x = std::stod(v);
            } catch (const std::exception&) {
            }
            return x >= 0.0 ? std::string() : "must be 0 or more seconds, or inf";
          },
          "SECONDS"))
      ->capture_default_str();
  sub->add_option("--memory-limit", opt->memoryLimitMib,
                  "ECBS: MiB its tables and constraint tree may hold (exit 6 beyond)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--w", opt->planner.w, "ECBS suboptimality factor")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  sub->add_option("--reschedule", opt->planner.reschedule, "SIPP re-prioritisation on failure")
      ->check(CLI::IsMember({"none", "rule-based", "random"}))
      ->capture_default_str();
  registry.add(sub, [opt] {
    const Scenario s = loadInputScenario(opt->input);
    auto planner = makePlanner(opt->algo);
    checkSupported(*planner, s);
    opt->planner.timeLimit = opt->timeLimit > 0.0 ? opt->timeLimit : kInfinity;
    opt->planner.memoryLimitBytes = opt->memoryLimitMib * (1 << 20);
    Plan plan = planner->solve(s, opt->planner);
    // The plan names what it was made from, so that validate and simulate take the same rows.
    plan.stats.set("scenario", opt->input.scenario);
    const StatValue* solved = plan.stats.find("solved");
    const bool ok = solved && std::get<bool>(*solved);
    if (!opt->output.empty() && ok) writePlanFile(opt->output, plan);
    if (!ok) {
      const StatValue* msg = plan.stats.find("message");
      std::cerr << "wfsim: " << opt->input.scenario << ": " << opt->algo
                << " failed: " << (msg ? std::get<std::string>(*msg) : "no plan") << "\n";
      auto flag = [&](const char* key) {
        const StatValue* v = plan.stats.find(key);
        return v && std::holds_alternative<bool>(*v) && std::get<bool>(*v);
      };
      if (flag("memory_limit_hit")) return kExitMemoryLimit;
      return flag("time_limit_hit") ? kExitTimeLimit : kExitPlanningFailed;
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

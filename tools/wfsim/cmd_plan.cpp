#include <iostream>

#include "commands.hpp"
#include "inputs.hpp"
#include "params.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/planner.hpp"

namespace wfsim::cli {

// plan's --time-limit when none is given: long enough for every shipped benchmark, short enough
// that an unsolvable instance ends.
constexpr double kDefaultPlanTimeLimit = 60.0;

// The flags that set a planner parameter of the same name, where the planner declares it.
struct ParamAlias {
  const char* flag;
  const char* key;
  const char* help;
};
constexpr ParamAlias kParamAliases[] = {
    {"--delta", "delta", "Repair: wait increment (--param delta=...)"},
    {"--order", "order", "Priority order (--param order=...)"},
    {"--w", "w", "ECBS suboptimality factor (--param w=...)"},
    {"--reschedule", "reschedule", "SIPP re-prioritisation on failure (--param reschedule=...)"},
    {"--memory-limit", "memory_limit",
     "ECBS, LaCAM: MiB their tables and search may hold, exit 6 beyond (--param "
     "memory_limit=...)"},
};

void addPlanCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string algo = "aa-repair";
    std::string output;
    double timeLimit = kDefaultPlanTimeLimit;
    std::uint64_t seed = 1;
    std::vector<std::string> params;
    std::vector<std::string> aliases = std::vector<std::string>(std::size(kParamAliases));
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("plan", "Plan collision-free trajectories for a scenario");
  addInputOptions(sub, opt->input, false);
  sub->add_option("--algo", opt->algo, "Algorithm")
      ->check(CLI::IsMember(plannerNames()))
      ->capture_default_str();
  // After --algo, whose value its callback reads.
  sub->add_flag_callback(
      "--help-params",
      [opt] {
        printParams(std::cout, *makePlanner(opt->algo));
        throw CLI::Success();
      },
      "List the parameters of --algo and stop");
  sub->add_option("-o,--output", opt->output, "Plan YAML to write (default: print the statistics)");
  sub->add_option("--param", opt->params,
                  "KEY=VALUE: set a parameter of --algo (repeatable; see --help-params)");
  for (std::size_t i = 0; i < std::size(kParamAliases); ++i) {
    sub->add_option(kParamAliases[i].flag, opt->aliases[i], kParamAliases[i].help);
  }
  sub->add_option("--seed", opt->seed, "Seed for --order random and --reschedule random")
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
  registry.add(sub, [opt] {
    if (!opt->output.empty()) (void)outputTarget(opt->output);  // refused before planning
    const Scenario s = loadInputScenario(opt->input);
    auto planner = makePlanner(opt->algo);
    ParamValues params =
        paramValuesFor(*planner, parseParamSettings(opt->params), false, opt->seed);
    for (std::size_t i = 0; i < std::size(kParamAliases); ++i) {
      const ParamAlias& alias = kParamAliases[i];
      if (opt->aliases[i].empty()) continue;
      // A flag the planner would not read is refused rather than ignored.
      if (!params.declares(alias.key)) {
        std::string known;
        for (const ParamSpec& p : params.specs()) known += (known.empty() ? "" : ", ") + p.name;
        throw InputError(alias.flag, opt->algo + " has no parameter " + alias.key + " (" +
                                         (known.empty() ? "it takes none" : "it takes " + known) +
                                         ")");
      }
      params.set(alias.key, opt->aliases[i], alias.flag);
    }
    Evaluation result =
        runPlanner(*planner, s, params, opt->timeLimit > 0.0 ? opt->timeLimit : kInfinity);
    Plan& plan = result.plan;
    // The plan names what it was made from, so that validate and simulate take the same rows.
    plan.source = planSourceOf(opt->input, s);
    if (!result.status.solved()) {
      std::cerr << "wfsim: " << opt->input.scenario << ": " << opt->algo
                << " failed: " << result.status.message << "\n";
      return exitCodeOf(result.status.kind);
    }
    checkTimeRange(plan);  // the same with -o and without
    if (!opt->output.empty()) writePlanFile(opt->output, plan);
    // With -o -, standard output holds the plan: the statistics go to standard error.
    std::ostream& report = isStandardOutput(opt->output) ? std::cerr : std::cout;
    report << "statistics:\n";
    for (const auto& [key, value] : plan.stats.items()) {
      report << "  " << key << ": ";
      std::visit([&report](const auto& v) { report << std::boolalpha << v; }, value);
      report << "\n";
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace wfsim::cli

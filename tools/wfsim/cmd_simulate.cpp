#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "flag_rules.hpp"
#include "inputs.hpp"
#include "sim_flags.hpp"
#include "wfsim/dependency_graph.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::cli {

namespace {

int agentIndex(const Scenario& s, const std::string& who) {
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (s.agents[i].name == who) return static_cast<int>(i);
  }
  int index = -1;
  auto [ptr, ec] = std::from_chars(who.data(), who.data() + who.size(), index);
  if (ec == std::errc() && ptr == who.data() + who.size() && index >= 0 &&
      index < static_cast<int>(s.agents.size()))
    return index;
  throw InputError("--delay", "no agent named '" + who + "' in the scenario");
}

}  // namespace

void addSimulateCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string mode = "detect";
    std::string output;
    bool failOnContact = false;
    std::vector<std::string> delays;
    std::string slowdown;
    std::string stalls;
    std::string execution = "timed";
    std::string executedPlan;
    int graphOnly = 0;
    sim::SimOptions sim;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Execute a plan with Box2D disc robots and count the contacts");
  addInputOptions(sub, opt->input, true);
  sub->add_option("--hz", opt->sim.hz, "Physics steps per second")
      ->check(CLI::Range(1.0, 1e5))
      ->capture_default_str();
  sub->add_option("--max-steps", opt->sim.maxSteps,
                  "Most physics steps a run may take; a longer one is refused up front (exit 2; "
                  "ordered: one whose schedule with its faults is longer), and an ordered run "
                  "that reaches the limit ends unfinished (exit 7)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--mode", opt->mode,
                  "detect (robots stay on their reference, overlaps are counted) or physical "
                  "(robots push each other)")
      ->check(CLI::IsMember({"detect", "physical"}))
      ->capture_default_str();
  sub->add_option("--tolerance", opt->sim.tolerance,
                  "Box2D overlap depth that counts as a contact (sampled at each step; the exact "
                  "check of validate and the planners uses 1e-6)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Result YAML to write");
  sub->add_flag("--fail-on-contact", opt->failOnContact, "Exit with 3 when any contact occurred");
  sub->add_option("--delay", opt->delays,
                  "AGENT:T:D, the agent stops at time T for D (repeatable: --delay A --delay B)")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--slowdown", opt->slowdown,
                  "P:FACTOR:SEED, each robot runs FACTOR times slower with probability P");
  sub->add_option("--execution", opt->execution,
                  "timed (every robot plays its schedule against the clock) or ordered (robots "
                  "keep the plan's order of passage and are held instead of colliding)");
  sub->add_option("--stalls", opt->stalls,
                  "P:DMIN:DMAX:SEED, before each move every robot stalls with probability P for "
                  "a time drawn uniformly from [DMIN, DMAX]");
  sub->add_option("--max-accel", opt->sim.maxAccel,
                  "Physical mode: each body's acceleration limit (cells/s^2)");
  sub->add_option("--max-speed", opt->sim.maxSpeed,
                  "Physical mode: each body's speed limit (cells/s)");
  sub->add_option("--executed-plan", opt->executedPlan,
                  "Ordered detect-mode run: write the executed motion as a plan file");
  sub->add_option("--graph-only", opt->graphOnly,
                  "Ordered: build the dependency graph this many times, print its size and the "
                  "fastest and median build time, and do not simulate (a benchmark)")
      ->check(CLI::Range(1, 1000));
  registry.add(sub, [opt, sub] {
    const bool ordered = parseExecution(opt->execution) == sim::Execution::kOrdered;
    if (opt->mode != "physical") {
      refuseGiven(*sub, {"--max-accel", "--max-speed"},
                  "limits a body's dynamics, so it needs --mode physical");
    }
    if (opt->graphOnly > 0) {
      refuseGiven(
          *sub,
          {"-o", "--executed-plan", "--fail-on-contact", "--delay", "--slowdown", "--stalls",
           "--mode", "--max-accel", "--max-speed", "--hz", "--max-steps", "--tolerance"},
          "does nothing with --graph-only, which builds the dependency graph and does not "
          "simulate");
    }
    if (!opt->executedPlan.empty() && !(ordered && opt->mode == "detect"))
      throw InputError("--executed-plan", "needs --execution ordered in detect mode");
    if (opt->graphOnly > 0 && !ordered)
      throw InputError("--graph-only", "needs --execution ordered");
    const bool resultToStdout = isStandardOutput(opt->output);
    const bool planToStdout = isStandardOutput(opt->executedPlan);
    if (resultToStdout && planToStdout)
      throw InputError("--executed-plan", "- is standard output, which -o - takes already");
    for (const std::string& out : {opt->output, opt->executedPlan}) {
      if (!out.empty()) (void)outputTarget(out);  // refused before simulating
    }
    const LoadedRun run = loadScenarioAndPlan(opt->input, true);
    const Scenario& s = run.scenario;
    const Plan& plan = run.plan;
    sim::SimOptions o = opt->sim;
    o.mode = opt->mode == "physical" ? sim::Mode::kPhysical : sim::Mode::kDetect;
    for (const std::string& d : opt->delays) {
      const auto f = threeFields(d, "--delay", "AGENT:T:D");
      o.delays.push_back({agentIndex(s, f[0]), parseDoubleField(f[1], "--delay", "the time"),
                          parseDoubleField(f[2], "--delay", "the duration")});
    }
    if (!opt->slowdown.empty()) o.slowdown = parseSlowdown(opt->slowdown);
    if (!opt->stalls.empty()) o.stalls = parseStalls(opt->stalls);
    o.execution = ordered ? sim::Execution::kOrdered : sim::Execution::kTimed;
    if (ordered) {
      // Ordering keeps the plan's own separation; a colliding plan has none to keep.
      const ValidationReport report = validatePlan(s, plan);
      if (!report.valid()) {
        std::cerr << "wfsim: " << opt->input.plan << ": ordered execution needs a valid plan, "
                  << (report.errors.empty() ? describe(report.conflicts.front(), s)
                                            : report.errors.front())
                  << "\n";
        return kExitConflict;
      }
    }
    if (opt->graphOnly > 0) {
      std::vector<double> times;
      long long deps = 0;
      for (int k = 0; k < opt->graphOnly; ++k) {
        const DependencyGraph g(s, plan);
        times.push_back(g.buildSeconds());
        deps = static_cast<long long>(g.dependencies().size());
      }
      std::sort(times.begin(), times.end());
      std::printf(
          "dependency graph: %zu robots, %lld dependencies, built in %.3f ms (fastest of "
          "%d), median %.3f ms\n",
          s.agents.size(), deps, times.front() * 1e3, opt->graphOnly,
          times[times.size() / 2] * 1e3);
      return kExitOk;
    }
    const sim::SimResult r = sim::simulate(s, plan, o);
    if (!opt->output.empty()) sim::writeSimResultFile(opt->output, r, s);
    if (!opt->executedPlan.empty()) {
      Plan executed = sim::executedReference(plan, r);
      executed.stats = Statistics{};
      for (AgentPlan& a : executed.schedule) a.stats = Statistics{};
      // The figures of the schedule as executed, also when the run did not finish.
      fillCommonStatistics(executed, s, "ordered-execution", true, r.wallTime);
      executed.stats.set("solved", r.allReached);
      executed.source = planSourceOf(opt->input, s);
      writePlanFile(opt->executedPlan, executed);
    }
    (resultToStdout || planToStdout ? std::cerr : std::cout) << sim::summaryLine(r) << "\n";
    if (r.unfinished != sim::Unfinished::kNo) {
      std::cerr << "wfsim: " << sim::unfinishedMessage(r, o.maxSteps) << "\n";
      return kExitUnfinished;
    }
    const bool contact = r.robotContacts + r.wallContacts > 0;
    return opt->failOnContact && contact ? kExitConflict : kExitOk;
  });
}

}  // namespace wfsim::cli

// wfsim lifelong: Token Passing or lifelong PIBT over a lifelong scenario's task stream (a wfsim
// scenario or a LoRR problem); writes the run as an ordinary plan (validate, simulate and render
// read it) followed by the task log, and for PIBT the LoRR output JSON that PlanViz reads.

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "inputs.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::cli {

namespace {

// Resident memory of this process in KiB, from /proc (0 where there is none).
long residentKib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

}  // namespace

void addLifelongCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    LifelongOptions run;
    std::string output;
    std::string lorrOutput;
    int progress = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "lifelong",
      "Token Passing (well-formed problems) or lifelong PIBT (any) over a lifelong scenario or "
      "LoRR problem");
  addInputOptions(sub, opt->input, false);
  sub->add_option("--algo,--planner", opt->run.planner,
                  "Lifelong planner: Token Passing with c-repair, aa-repair, c-sipp or aa-sipp, "
                  "or pibt")
      ->check(CLI::IsMember(lifelongPlannerNames()))
      ->capture_default_str();
  sub->add_option("--steps", opt->run.steps,
                  "Stop at time N (N time steps); the count is the tasks finished by then "
                  "(default: run until every task is finished)")
      ->check(CLI::PositiveNumber);
  sub->add_option(
         "--scheduler", opt->run.scheduler,
         "pibt: which free robot takes which task (greedy: the nearest first errand; lorr: "
         "the task finished soonest, the LoRR 2024 start kit's rule)")
      ->check(CLI::IsMember(lifelongSchedulerNames()))
      ->capture_default_str();
  sub->add_option("--seed", opt->run.seed, "pibt: seed of the tie-breaking")->capture_default_str();
  sub->add_option("--time-limit", opt->run.timeLimit,
                  "CPU seconds of planning for the whole run; the run stops there (exit 4)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--horizon", opt->run.horizon,
                  "Token Passing: assign no task after this time (default: none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--delta", opt->run.delta, "Repair wait increment")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Run YAML to write: the plan, then the task log");
  sub->add_option("--lorr-output", opt->lorrOutput,
                  "pibt: the LoRR output JSON to write (action model MAPF), which PlanViz reads");
  sub->add_option("--progress", opt->progress,
                  "Every N tasks (pibt: steps), print the mean planning time of the last N and the "
                  "resident memory to standard error")
      ->check(CLI::NonNegativeNumber);
  registry.add(sub, [opt, sub] {
    // Only the repair planners wait-adjust; the flag is refused rather than ignored.
    if (sub->count("--delta") > 0 && opt->run.planner != "c-repair" &&
        opt->run.planner != "aa-repair")
      throw InputError("--delta", opt->run.planner +
                                      " has no parameter delta (only c-repair and "
                                      "aa-repair wait-adjust)");
    if (!opt->output.empty()) (void)outputTarget(opt->output);  // refused before the run
    if (!opt->lorrOutput.empty()) (void)outputTarget(opt->lorrOutput);
    if (!opt->output.empty() && isStandardOutput(opt->output) && isStandardOutput(opt->lorrOutput)) {
      throw InputError("--lorr-output", "and -o cannot both be standard output");
    }
    const Scenario s = loadInputScenario(opt->input);
    if (!s.lifelong) throw InputError(opt->input.scenario, "has no 'tasks' (not lifelong)");
    if (s.agents.empty() && !s.tasks.empty()) {
      throw InputError(opt->input.scenario, "has " + std::to_string(s.tasks.size()) +
                                                " task(s) and no robot to deliver them");
    }
    const bool pibt = opt->run.planner == "pibt";
    if (s.lorr && opt->run.steps == 0) {
      throw InputError("--steps", "a LoRR problem reveals tasks without end: give --steps N");
    }
    if (!opt->lorrOutput.empty() && !pibt) {
      throw InputError("--lorr-output", "needs --algo pibt (its robots move one cell a step)");
    }
    if (!pibt) {
      const WellFormedReport wfi = checkWellFormed(s);
      if (!wfi.wellFormed) {
        std::cerr << "wfsim: " << opt->input.scenario << ": not well-formed MAPD: " << wfi.problem
                  << " (Token Passing needs well-formed problems; --algo pibt takes any)\n";
        return static_cast<int>(kExitPlanningFailed);
      }
    }
    LifelongOptions run = opt->run;
    int planned = 0;
    double window = 0.0;
    if (opt->progress > 0) {
      run.onTask = [&, every = opt->progress](int task, double seconds) {
        window += seconds;
        if (++planned % every == 0) {
          std::cerr << (task < 0 ? "steps " : "tasks ") << planned << ": " << 1e3 * window / every
                    << (task < 0 ? " ms per step" : " ms per task") << ", resident "
                    << residentKib() / 1024.0 << " MiB\n";
          window = 0.0;
        }
      };
    }
    LifelongRun r = runLifelong(s, run);
    r.plan.source = planSourceOf(opt->input, s);
    checkTimeRange(r.plan);  // a run its own validate could not read is no run to report
    if (!opt->output.empty()) {
      std::ostringstream text;
      writeLifelongRun(text, s, r);
      writeOutputFile(opt->output, text.str());
    }
    if (!opt->lorrOutput.empty()) {
      std::ostringstream text;
      writeLorrOutput(text, s, r);
      writeOutputFile(opt->lorrOutput, text.str());
    }
    const LifelongMetrics& m = r.metrics;
    std::ostream& report = isStandardOutput(opt->output) ? std::cerr : std::cout;
    report << "lifelong " << opt->run.planner << ": " << s.agents.size() << " robots, ";
    if (m.steps > 0) {
      report << m.steps << " steps, tasks_finished " << m.delivered << " of " << m.tasks
             << (s.lorr ? " revealed" : "");
    } else {
      report << m.delivered << "/" << m.tasks << " tasks delivered";
    }
    report << ", throughput " << m.throughput << " per 100 time units, service time mean "
           << m.serviceMean << " p95 " << m.serviceP95 << ", makespan " << m.makespan;
    if (pibt) {
      report << ", planning per step mean " << 1e3 * m.stepMean << " ms max " << 1e3 * m.stepMax
             << " ms";
    } else {
      report << ", planning per task mean " << 1e3 * m.planMean << " ms p99 " << 1e3 * m.planP99
             << " ms";
    }
    report << ", total " << m.planTotal << " s, ";
    if (!pibt) report << "parking moves " << m.parkingMoves << ", ";
    report << "radius " << r.radius << "\n";
    if (r.timedOut) {
      std::cerr << "wfsim: " << r.message << "\n";
      return static_cast<int>(kExitTimeLimit);
    }
    if (!r.complete) {
      std::cerr << "wfsim: " << r.message << "\n";
      return static_cast<int>(kExitPlanningFailed);
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace wfsim::cli

// wfsim lifelong: Token Passing over a lifelong scenario's task stream; writes the run as an
// ordinary plan (validate, simulate and render read it) followed by the task log.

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
    int progress = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "lifelong", "Token Passing over a lifelong scenario's pickup-and-delivery tasks");
  addInputOptions(sub, opt->input, false);
  sub->add_option("--planner", opt->run.planner, "Single-robot planner")
      ->check(CLI::IsMember(lifelongPlannerNames()))
      ->capture_default_str();
  sub->add_option("--horizon", opt->run.horizon, "Assign no task after this time (default: none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--delta", opt->run.delta, "Repair wait increment")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Run YAML to write: the plan, then the task log");
  sub->add_option("--progress", opt->progress,
                  "Every N tasks, print the mean planning time of the last N and the resident "
                  "memory to standard error")
      ->check(CLI::NonNegativeNumber);
  registry.add(sub, [opt, sub] {
    // Only the repair planners wait-adjust; the flag is refused rather than ignored.
    if (sub->count("--delta") > 0 && opt->run.planner != "c-repair" &&
        opt->run.planner != "aa-repair")
      throw InputError("--delta", opt->run.planner +
                                      " has no parameter delta (only c-repair and "
                                      "aa-repair wait-adjust)");
    if (!opt->output.empty()) (void)outputTarget(opt->output);  // refused before the run
    const Scenario s = loadInputScenario(opt->input);
    if (!s.lifelong) throw InputError(opt->input.scenario, "has no 'tasks' (not lifelong)");
    if (s.agents.empty() && !s.tasks.empty()) {
      throw InputError(opt->input.scenario, "has " + std::to_string(s.tasks.size()) +
                                                " task(s) and no robot to deliver them");
    }
    const WellFormedReport wfi = checkWellFormed(s);
    if (!wfi.wellFormed) {
      std::cerr << "wfsim: " << opt->input.scenario << ": not well-formed MAPD: " << wfi.problem
                << "\n";
      return static_cast<int>(kExitPlanningFailed);
    }
    LifelongOptions run = opt->run;
    int planned = 0;
    double window = 0.0;
    if (opt->progress > 0) {
      run.onTask = [&, every = opt->progress](int, double seconds) {
        window += seconds;
        if (++planned % every == 0) {
          std::cerr << "tasks " << planned << ": " << 1e3 * window / every
                    << " ms per task, resident " << residentKib() / 1024.0 << " MiB\n";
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
    const LifelongMetrics& m = r.metrics;
    (isStandardOutput(opt->output) ? std::cerr : std::cout)
        << "lifelong " << opt->run.planner << ": " << s.agents.size() << " robots, " << m.delivered
        << "/" << m.tasks << " tasks delivered, throughput " << m.throughput
        << " per 100 time units, service time mean " << m.serviceMean << " p95 " << m.serviceP95
        << ", makespan " << m.makespan << ", planning per task mean " << 1e3 * m.planMean
        << " ms p99 " << 1e3 * m.planP99 << " ms, total " << m.planTotal << " s, parking moves "
        << m.parkingMoves << "\n";
    if (!r.complete) {
      std::cerr << "wfsim: " << r.message << "\n";
      return static_cast<int>(kExitPlanningFailed);
    }
    return static_cast<int>(kExitOk);
  });
}

}  // namespace wfsim::cli

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/render/renderer.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::cli {

namespace {

// The demo's checks on a plan, one-shot or lifelong: validate it exactly, execute it in Box2D,
// render a still at `stillAt` and the video; exit 0 only when valid and free of contacts.
int validateSimulateRender(const Scenario& s, const Plan& plan, const render::RenderOptions& video,
                           double stillAt, const std::filesystem::path& dir) {
  const ValidationReport report = validatePlan(s, plan);
  std::cout << "validate: " << (report.valid() ? "valid" : "INVALID") << ", "
            << report.conflicts.size() << " conflicts\n";

  const sim::SimResult result = sim::simulate(s, plan, sim::SimOptions{});
  sim::writeSimResultFile(dir / "sim.yaml", result, s);
  std::cout << "simulate: " << result.robotContacts << " robot-robot and " << result.wallContacts
            << " robot-wall contacts in Box2D, " << result.steps << " steps, "
            << result.realTimeFactor << "x real time -> " << (dir / "sim.yaml").string() << "\n";
  render::renderStill(s, plan, &result, stillAt, video, dir / "demo.png");
  const render::RenderSummary summary =
      render::renderVideo(s, plan, &result, video, dir / "demo.mp4");
  std::cout << "render:   " << summary.frames << " frames ("
            << render::durationText(static_cast<double>(summary.frames) / video.fps)
            << " of video, --speed " << video.speed << ") at " << video.width << "x" << video.height
            << ", " << summary.fps() << " fps -> " << (dir / "demo.mp4").string()
            << ", still at t = " << stillAt << " -> " << (dir / "demo.png").string() << "\n";
  const int contacts = result.robotContacts + result.wallContacts;
  std::cout << "contacts: " << contacts << "\n";
  return report.valid() && contacts == 0 ? kExitOk : kExitConflict;
}

// demo --lifelong: Token Passing over the scenario's tasks, then validate, simulate and render
// the run with its tasks, as the one-shot demo does.
int runLifelongDemo(const std::string& scenarioPath, const std::string& algo,
                    const std::filesystem::path& dir) {
  const Scenario s = loadScenario(scenarioPath);
  if (!s.lifelong) throw InputError(scenarioPath, "has no 'tasks' (not lifelong)");
  const WellFormedReport wfi = checkWellFormed(s);
  if (!wfi.wellFormed) {
    std::cerr << "wfsim: " << scenarioPath << ": not well-formed MAPD: " << wfi.problem << "\n";
    return kExitPlanningFailed;
  }
  LifelongOptions options;
  options.planner = algo;
  LifelongRun run = runLifelong(s, options);
  if (!run.complete) {
    std::cerr << "wfsim: " << scenarioPath << ": " << algo << ": " << run.message << "\n";
    return kExitPlanningFailed;
  }
  run.plan.source = {scenarioPath, static_cast<int>(s.agents.size())};
  std::ostringstream text;
  writeLifelongRun(text, s, run);
  writeOutputFile(dir / "run.yaml", text.str());
  const LifelongMetrics& m = run.metrics;
  std::cout << "lifelong: " << algo << ", " << s.agents.size() << " robots, " << m.delivered << "/"
            << m.tasks << " tasks delivered by t = " << m.makespan << ", service time mean "
            << m.serviceMean << ", " << 1e3 * m.planMean << " ms of planning per task -> "
            << (dir / "run.yaml").string() << "\n";

  render::RenderOptions video;
  video.progress = stderrIsTerminal();
  video.tasks = &run.log;
  // The run is long: a speed that gives about a minute of video, and a still a quarter in.
  video.speed = render::speedForLength(run.plan, video, 60.0);
  return validateSimulateRender(s, run.plan, video, 0.25 * m.makespan, dir);
}

}  // namespace

// The main job on one scenario: plan, validate exactly, execute in Box2D, and render a video.
void addDemoCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string scenario;
    std::string algo = "aa-repair";
    std::string outDir = "out";
    bool lifelong = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Plan, validate, simulate and render a scenario (default: the shipped demo)");
  sub->add_option("scenario", opt->scenario,
                  "Scenario YAML (default: scenarios/demo.yaml beside the source tree)");
  sub->add_option("--algo", opt->algo, "Algorithm (with --lifelong: its single-robot planner)");
  sub->add_flag("--lifelong", opt->lifelong,
                "A lifelong run (default scenarios/ma-warehouse-lifelong.yaml): Token Passing, "
                "then validate, simulate and render with its tasks; writes run.yaml");
  sub->add_option("-o,--output-dir", opt->outDir,
                  "Folder for plan.yaml, sim.yaml, demo.mp4 and demo.png");
  registry.add(sub, [opt]() -> int {
    const std::string scenarioPath =
        opt->scenario.empty()
            ? std::string(sourceDir()) +
                  (opt->lifelong ? "/scenarios/ma-warehouse-lifelong.yaml" : "/scenarios/demo.yaml")
            : opt->scenario;
    const std::vector<std::string> known = opt->lifelong ? lifelongPlannerNames() : plannerNames();
    if (std::find(known.begin(), known.end(), opt->algo) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError("--algo", "unknown " +
                                     std::string(opt->lifelong ? "lifelong planner" : "algorithm") +
                                     " '" + opt->algo + "' (one of " + names + ")");
    }
    std::filesystem::create_directories(opt->outDir);
    const std::filesystem::path dir(opt->outDir);
    if (opt->lifelong) return runLifelongDemo(scenarioPath, opt->algo, dir);
    const Scenario s = loadScenario(scenarioPath);

    Evaluation run = runPlanner(opt->algo, s);
    if (!run.status.solved()) {
      std::cerr << "wfsim: " << scenarioPath << ": " << opt->algo
                << " failed: " << run.status.message << "\n";
      return exitCodeOf(run.status.kind);
    }
    Plan& plan = run.plan;
    plan.source = {scenarioPath, static_cast<int>(s.agents.size())};
    writePlanFile(dir / "plan.yaml", plan);
    // Measured against the bound of the planner's own motion model: any-angle plans beat the
    // 4-connected one.
    const std::string model = run.anyAngleBounds ? "_any_angle" : "";
    std::cout << "plan:     " << opt->algo << ", " << s.agents.size() << " agents in "
              << run.runtime * 1e3 << " ms, flowtime "
              << plan.stats.number("flowtime_ratio" + model) << "x and makespan "
              << plan.stats.number("makespan_ratio" + model) << "x the "
              << (run.anyAngleBounds ? "any-angle" : "4-connected") << " lower bounds -> "
              << (dir / "plan.yaml").string() << "\n";

    render::RenderOptions video;
    video.progress = stderrIsTerminal();
    // A still a quarter into the run, when the warehouse is busy.
    return validateSimulateRender(s, plan, video, 0.25 * plan.stats.number("makespan"), dir);
  });
}

}  // namespace wfsim::cli

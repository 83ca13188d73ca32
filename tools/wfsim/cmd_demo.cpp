#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/render/renderer.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::cli {

// The main job on one scenario: plan, validate exactly, execute in Box2D, and render a video.
void addDemoCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string scenario;
    std::string algo = "aa-repair";
    std::string outDir = "out";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Plan, validate, simulate and render a scenario (default: the shipped demo)");
  sub->add_option("scenario", opt->scenario,
                  "Scenario YAML (default: scenarios/demo.yaml beside the source tree)");
  sub->add_option("--algo", opt->algo, "Algorithm")->check(CLI::IsMember(plannerNames()));
  sub->add_option("-o,--output-dir", opt->outDir,
                  "Folder for plan.yaml, sim.yaml, demo.mp4 and demo.png");
  registry.add(sub, [opt] {
    const std::string scenarioPath = opt->scenario.empty()
                                         ? std::string(WFSIM_SOURCE_DIR) + "/scenarios/demo.yaml"
                                         : opt->scenario;
    const Scenario s = loadScenario(scenarioPath);
    std::filesystem::create_directories(opt->outDir);
    const std::filesystem::path dir(opt->outDir);

    Evaluation run = runPlanner(opt->algo, s);
    if (!run.status.solved()) {
      std::cerr << "wfsim: " << scenarioPath << ": " << opt->algo
                << " failed: " << run.status.message << "\n";
      return exitCodeOf(run.status.kind);
    }
    Plan& plan = run.plan;
    plan.source = {scenarioPath, static_cast<int>(s.agents.size())};
    writePlanFile(dir / "plan.yaml", plan);
    std::cout << "plan:     " << opt->algo << ", " << s.agents.size() << " agents in "
              << run.runtime * 1e3 << " ms, flowtime " << plan.stats.number("flowtime_ratio")
              << "x and makespan " << plan.stats.number("makespan_ratio")
              << "x the lower bounds -> " << (dir / "plan.yaml").string() << "\n";

    const ValidationReport report = validatePlan(s, plan);
    std::cout << "validate: " << (report.valid() ? "valid" : "INVALID") << ", "
              << report.conflicts.size() << " conflicts\n";

    const sim::SimResult result = sim::simulate(s, plan, sim::SimOptions{});
    sim::writeSimResultFile(dir / "sim.yaml", result, s);
    std::cout << "simulate: " << result.robotContacts << " robot-robot and " << result.wallContacts
              << " robot-wall contacts in Box2D, " << result.steps << " steps, "
              << result.realTimeFactor << "x real time -> " << (dir / "sim.yaml").string() << "\n";
    render::RenderOptions video;
    video.progress = stderrIsTerminal();
    // A still a quarter into the run, when the warehouse is busy.
    const double stillAt = 0.25 * plan.stats.number("makespan");
    render::renderStill(s, plan, &result, stillAt, video, dir / "demo.png");
    const render::RenderSummary summary =
        render::renderVideo(s, plan, &result, video, dir / "demo.mp4");
    std::cout << "render:   " << summary.frames << " frames at " << video.width << "x"
              << video.height << ", " << summary.fps() << " fps -> " << (dir / "demo.mp4").string()
              << ", still at t = " << stillAt << " -> " << (dir / "demo.png").string() << "\n";
    const int contacts = result.robotContacts + result.wallContacts;
    std::cout << "contacts: " << contacts << "\n";
    return static_cast<int>(report.valid() && contacts == 0 ? kExitOk : kExitConflict);
  });
}

}  // namespace wfsim::cli

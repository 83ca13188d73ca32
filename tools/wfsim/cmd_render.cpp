#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/renderer.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::cli {
namespace {

// "1280x720" -> width and height.
void parseSize(const std::string& text, render::RenderOptions& o) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X')) {
    throw InputError("--size", "expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'");
  }
  o.width = w;
  o.height = h;
}

}  // namespace

void addRenderCommand(CLI::App& app, Registry& registry) {
  struct Options {
    std::string scenario;
    std::string plan;
    std::string sim;
    std::string out;
    std::string size = "1280x720";
    std::optional<double> at;
    render::RenderOptions render;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "render", "Draw an execution offscreen: an mp4, a folder of PNG frames, or one PNG (--at)");
  sub->add_option("scenario", opt->scenario, "Scenario YAML or .scen")->required();
  sub->add_option("plan", opt->plan, "Plan YAML")->required();
  sub->add_option("--sim", opt->sim,
                  "Simulation result: robots in contact are drawn red, and moved as executed "
                  "(its delays and slowdowns)");
  sub->add_option("-o,--out", opt->out, "OUT.mp4, DIR/ for PNG frames, or still.png with --at")
      ->required();
  sub->add_option("--at", opt->at, "Render the one frame at this time (seconds) to a PNG");
  sub->add_option("--fps", opt->render.fps, "Frames per second of video")->capture_default_str();
  sub->add_option("--size", opt->size, "Frame size WIDTHxHEIGHT")->capture_default_str();
  sub->add_option("--speed", opt->render.speed, "Simulated seconds per video second")
      ->capture_default_str();
  sub->add_option("--from", opt->render.from, "First frame's time (seconds)")
      ->capture_default_str();
  sub->add_option("--to", opt->render.to, "Last frame's time (seconds; default: the plan's end)");
  registry.add(sub, [opt] {
    parseSize(opt->size, opt->render);
    const std::filesystem::path out = opt->out;
    const bool still = opt->at.has_value();
    if (still && out.extension() != ".png") {
      throw InputError("-o", "--at writes one PNG: name a .png file, not '" + opt->out + "'");
    }
    if (!still && out.extension() == ".png") {
      throw InputError("-o", "a video is OUT.mp4 or DIR/; give --at T for one PNG");
    }
    const Scenario s = loadScenario(opt->scenario);
    Plan plan = readPlanFile(opt->plan);
    matchScheduleToScenario(plan, s, opt->plan);
    std::optional<sim::SimResult> contacts;
    if (!opt->sim.empty()) {
      contacts = sim::readSimResultFile(opt->sim, s);
      // Draw the robots where the run moved them: its delays and slowdowns applied.
      if (!contacts->delays.empty() || contacts->slowdown || contacts->stalls ||
          !contacts->executed.empty()) {
        plan = sim::executedReference(plan, *contacts);
        std::cout << "drawing the executed motion: " << contacts->delays.size() << " delay(s)"
                  << (contacts->slowdown ? " and a slowdown" : "") << " from " << opt->sim << "\n";
      }
    }
    const sim::SimResult* c = contacts ? &*contacts : nullptr;
    if (still) {
      render::renderStill(s, plan, c, *opt->at, opt->render, out);
      std::cout << "wrote " << opt->out << " (" << opt->render.width << "x" << opt->render.height
                << ", t = " << *opt->at << " s)\n";
      return kExitOk;
    }
    opt->render.progress = stderrIsTerminal();
    const render::RenderSummary r = render::renderVideo(s, plan, c, opt->render, out);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f", r.fps());
    std::cout << "wrote " << opt->out << ": " << r.frames << " frames in " << r.seconds << " s ("
              << rate << " fps, rendering and "
              << (render::isFrameFolder(out) ? "writing" : "encoding") << ")\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli

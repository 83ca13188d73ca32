#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "flag_rules.hpp"
#include "inputs.hpp"
#include "output_guard.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/render/renderer.hpp"
#include "wfsim/sim_result.hpp"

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

// "X0:Y0:X1:Y1" -> the cells X0..X1 x Y0..Y1 of the map.
render::Region parseZoom(const std::string& text, const GridMap& map) {
  double v[4];
  char c[3] = {}, extra = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c%lf%c%lf%c", &v[0], &c[0], &v[1], &c[1], &v[2], &c[2],
                  &v[3], &extra) != 7 ||
      c[0] != ':' || c[1] != ':' || c[2] != ':') {
    throw InputError("--zoom",
                     "expected X0:Y0:X1:Y1 (cells) such as 10:5:40:25, got '" + text + "'");
  }
  return render::cellRegion(map, v[0], v[1], v[2], v[3]);
}

// An agent by name, or by index when no agent has that name.
int findAgent(const Scenario& s, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (s.agents[i].name == name) return static_cast<int>(i);
  }
  if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos &&
      name.size() < 9 && std::stoi(name) < static_cast<int>(s.agents.size())) {
    return std::stoi(name);
  }
  throw InputError("--follow", "no agent '" + name + "' in " + file);
}

// A video longer than this is refused unless asked for (--speed, --to or --long).
constexpr double kLongVideoSeconds = 600.0;

// The video's frame count; one longer than kLongVideoSeconds is bad input unless `asked`, with the
// --speed that gives about a minute.
long long checkVideoLength(const Plan& plan, const render::RenderOptions& o, const std::string& out,
                           bool asked) {
  const long long frames = render::frameCount(plan, o);
  const double seconds = static_cast<double>(frames) / o.fps;
  if (asked || seconds <= kLongVideoSeconds) return frames;
  std::ostringstream text;
  text << "the video would last " << render::durationText(seconds) << " (" << frames
       << " frames at " << o.fps << " fps), more than 10 minutes: give --speed "
       << render::speedForLength(plan, o, 60.0)
       << " for about a minute, --to T for a part of the run, or --long for all of it";
  throw InputError(out, text.str());
}

}  // namespace

void addRenderCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string sim;
    std::string out;
    std::string size;
    std::string zoom;
    std::string follow;
    std::optional<double> at;
    bool long_ = false;
    render::RenderOptions render;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "render", "Draw an execution offscreen: an mp4, a folder of PNG frames, or one PNG (--at)");
  addInputOptions(sub, opt->input, true);
  sub->add_option("--sim", opt->sim,
                  "Simulation result: robots in contact are drawn red, and moved as executed "
                  "(its delays and slowdowns)");
  sub->add_option("-o,--output", opt->out, "OUT.mp4, DIR/ for PNG frames, or still.png with --at")
      ->required();
  sub->add_option("--at", opt->at, "Render the one frame at this time (seconds) to a PNG");
  sub->add_option("--fps", opt->render.fps, "Video: frames per second")->capture_default_str();
  sub->add_option("--size", opt->size,
                  "Frame size WIDTHxHEIGHT (default: within 1280x720, fitted to the map's or the "
                  "zoomed region's aspect)");
  sub->add_option("--zoom,--crop", opt->zoom,
                  "Render only the cells X0..X1 x Y0..Y1 of the map, given as X0:Y0:X1:Y1; with "
                  "--follow, the window's size");
  sub->add_option("--follow", opt->follow,
                  "Keep this agent (name, or index) centred and highlighted, its path ahead bold");
  sub->add_option("--speed", opt->render.speed, "Video: simulated seconds per video second")
      ->capture_default_str();
  sub->add_option("--from", opt->render.from, "Video: the first frame's time (seconds)")
      ->capture_default_str();
  sub->add_option("--to", opt->render.to,
                  "Video: the last frame's time (seconds; default: the plan's end)");
  sub->add_flag("--long", opt->long_,
                "Video: render one longer than 10 minutes (refused unless --speed, --to or this "
                "flag asks for it)");
  registry.add(sub, [opt, sub] {
    if (!opt->size.empty()) parseSize(opt->size, opt->render);
    const std::filesystem::path out = opt->out;
    const bool still = opt->at.has_value();
    if (still) {
      refuseGiven(*sub, {"--fps", "--speed", "--from", "--to", "--long"},
                  "applies to a video; --at renders one frame");
    }
    // A folder takes a video's frames; a device, a FIFO or "-" takes the PNG (--at) or the mp4
    // whatever its name.
    const bool folder = !still && render::isFrameFolder(out);
    const bool stream = !folder && outputTarget(out).kind == OutputKind::kStream;
    if (still && !stream && out.extension() != ".png") {
      throw InputError("-o", "--at writes one PNG: name a .png file, not '" + opt->out + "'");
    }
    if (!still && !stream && out.extension() == ".png") {
      throw InputError("-o", "a video is OUT.mp4 or DIR/; give --at T for one PNG");
    }
    // No partial .OUT.XXXXXX left on INT or TERM (beside a link's target, where it is written).
    std::optional<TemporaryOutputGuard> guard;
    if (!stream) guard.emplace(folder ? out : outputTarget(out).path);
    std::ostream& report = isStandardOutput(out) ? std::cerr : std::cout;
    const ShownRun run = loadShownRun(opt->input, opt->sim, &report);
    const Scenario& s = run.scenario;
    const Plan& plan = run.plan;
    const sim::SimResult* c = run.contacts();
    // A lifelong run's plan file carries its task log: the tasks are drawn too.
    const std::vector<TaskRecord> taskLog =
        s.lifelong ? readTaskLog(opt->input.plan, s) : std::vector<TaskRecord>{};
    if (!taskLog.empty()) opt->render.tasks = &taskLog;
    if (!opt->zoom.empty()) opt->render.view.zoom = parseZoom(opt->zoom, s.map);
    if (!opt->follow.empty())
      opt->render.view.follow = findAgent(s, opt->follow, opt->input.scenario);
    if (opt->size.empty()) {
      // Fitted to what is shown, so no half of the frame is empty canvas.
      const render::Region shown = opt->render.view.zoom.value_or(render::mapRegion(s.map));
      render::fittedFrameSize(opt->render.view.follow >= 0 && !opt->render.view.zoom
                                  ? render::Region{0, 0, 16, 9}
                                  : shown,
                              1280, 720, 720, opt->render.width, opt->render.height);
    }
    if (still) {
      render::renderStill(s, plan, c, *opt->at, opt->render, out);
      report << "wrote " << opt->out << " (" << opt->render.width << "x" << opt->render.height
             << ", t = " << *opt->at << " s)\n";
      return kExitOk;
    }
    const long long frames = checkVideoLength(
        plan, opt->render, opt->out, sub->count("--speed") + sub->count("--to") > 0 || opt->long_);
    std::ostringstream length;
    length << render::durationText(static_cast<double>(frames) / opt->render.fps) << " of video ("
           << opt->render.fps << " fps, --speed " << opt->render.speed << ")";
    opt->render.progress = stderrIsTerminal();
    opt->render.progressLog = !opt->render.progress;
    // Before the progress bar on a terminal; in a log the last line says it (an error is one
    // line).
    if (opt->render.progress)
      std::cerr << "rendering " << frames << " frames: " << length.str() << "\n";
    const render::RenderSummary r = render::renderVideo(s, plan, c, opt->render, out);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f", r.fps());
    report << "wrote " << opt->out << ": " << r.frames << " frames, " << length.str() << ", in "
           << r.seconds << " s (" << rate << " fps, rendering and "
           << (folder ? "writing" : "encoding") << ")\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "inputs.hpp"
#include "viewer_page.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/style.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::cli {
namespace {

// A JSON string; '<' escaped so that no name can close the page's script element.
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<' || c == '>' || c == '&') {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", u);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Nine significant digits: exact to well under a pixel, and a 250-robot page stays small.
std::string num(double v) {
  if (!std::isfinite(v)) return v > 0 ? "1e300" : "-1e300";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string cellJson(Cell c) {
  return "[" + std::to_string(c.x) + "," + std::to_string(c.y) + "]";
}

// The run as the page's DATA: map, agents with waypoints, contacts.
std::string viewerData(const Scenario& s, const Plan& plan, const sim::SimResult* result,
                       const std::string& title) {
  std::ostringstream out;
  std::string blocked;
  blocked.reserve(static_cast<std::size_t>(s.map.cellCount()));
  for (int y = 0; y < s.map.height(); ++y) {
    for (int x = 0; x < s.map.width(); ++x) blocked += s.map.blocked({x, y}) ? '1' : '0';
  }
  std::string algorithm = "plan";
  if (const StatValue* v = plan.stats.find("algorithm")) {
    if (const auto* a = std::get_if<std::string>(v)) algorithm = *a;
  }
  out << "{\"title\":" << jsonString(title) << ",\"algorithm\":" << jsonString(algorithm)
      << ",\"haveSim\":" << (result ? "true" : "false") << ",\"map\":{\"w\":" << s.map.width()
      << ",\"h\":" << s.map.height() << ",\"blocked\":\"" << blocked << "\"},\"agents\":[";
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const Agent& a = s.agents[i];
    const Trajectory& t = plan.schedule[i].trajectory;
    out << (i ? ",\n" : "\n") << "{\"name\":" << jsonString(a.name)
        << ",\"label\":" << jsonString(render::robotLabel(a.name, static_cast<int>(i)))
        << ",\"r\":" << num(a.radius) << ",\"start\":" << cellJson(a.start)
        << ",\"goal\":" << cellJson(a.goal) << ",\"depart\":" << num(render::departureTime(t))
        << ",\"arrive\":" << num(t.arrivalTime()) << ",\"wp\":[";
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const Waypoint& w = t.points[k];
      out << (k ? "," : "") << num(w.p.x()) << "," << num(w.p.y()) << "," << num(w.t);
    }
    out << "]}";
  }
  out << "],\"contacts\":[";
  if (result) {
    for (std::size_t k = 0; k < result->contacts.size(); ++k) {
      const sim::ContactRecord& c = result->contacts[k];
      const std::string other = c.b >= 0 ? s.agents[c.b].name
                                         : "wall (" + std::to_string(c.wallCell.x) + ", " +
                                               std::to_string(c.wallCell.y) + ")";
      out << (k ? ",\n" : "\n") << "{\"a\":" << c.a << ",\"b\":" << c.b
          << ",\"start\":" << num(c.start) << ",\"end\":" << num(c.end)
          << ",\"x\":" << num(c.position.x()) << ",\"y\":" << num(c.position.y())
          << ",\"depth\":" << num(c.maxDepth)
          << ",\"label\":" << jsonString(s.agents[c.a].name + " x " + other) << "}";
    }
  }
  out << "],\"holds\":[";  // ordered execution: who waited for whom, and when
  if (result) {
    for (std::size_t k = 0; k < result->holds.size(); ++k) {
      const sim::HoldRecord& h = result->holds[k];
      out << (k ? "," : "") << "{\"agent\":" << h.agent << ",\"waitsFor\":" << h.waitsFor
          << ",\"start\":" << num(h.start) << ",\"end\":" << num(h.end) << "}";
    }
  }
  out << "]}";
  return out.str();
}

}  // namespace

void addViewCommand(CLI::App& app, Registry& registry) {
  struct Options {
    InputOptions input;
    std::string sim;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "view",
      "Write one self-contained HTML page that plays the run in a browser: time slider, "
      "play/pause, speed, pan and zoom, click a robot for its path, waits and contacts");
  addInputOptions(sub, opt->input, true);
  sub->add_option("--sim", opt->sim,
                  "Simulation result: its contacts are listed and marked, its delays and "
                  "slowdowns applied to the motion");
  sub->add_option("-o,--output", opt->out, "The page to write, e.g. run.html")->required();
  registry.add(sub, [opt] {
    (void)outputTarget(opt->out);  // refused before reading the run
    const ShownRun run = loadShownRun(opt->input, opt->sim, nullptr);
    const Scenario& s = run.scenario;
    const std::optional<sim::SimResult>& result = run.result;
    const std::string title = opt->input.plan + (opt->sim.empty() ? "" : " + " + opt->sim);
    const std::string data = viewerData(s, run.plan, run.contacts(), title);
    std::string page = kViewerPage;
    const std::string marker = "/*WFSIM_DATA*/null";
    const std::size_t at = page.find(marker);
    if (at == std::string::npos) throw std::runtime_error("the viewer page lacks its data marker");
    page.replace(at, marker.size(), data);
    writeOutputFile(opt->out, page);
    (isStandardOutput(opt->out) ? std::cerr : std::cout)
        << "wrote " << opt->out << " (" << s.agents.size() << " robots, "
        << (result ? std::to_string(result->contacts.size()) + " contacts, " : "")
        << page.size() / 1024 << " KiB): open it in a browser\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli

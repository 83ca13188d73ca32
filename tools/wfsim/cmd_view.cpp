#include <iostream>
#include <optional>

#include "commands.hpp"
#include "inputs.hpp"
#include "viewer_data.hpp"
#include "viewer_page.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::cli {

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
      "play/pause, speed, pan and zoom, click a robot for its path, waits and contacts, a "
      "lifelong run's tasks");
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
    // A lifelong run's plan file carries its task log: the tasks are drawn too.
    const std::vector<TaskRecord> taskLog =
        s.lifelong ? readTaskLog(opt->input.plan, s) : std::vector<TaskRecord>{};
    ViewerRun data{&s,           &run.plan,
                   &run.planned, run.contacts(),
                   &taskLog,     opt->input.plan + (opt->sim.empty() ? "" : " + " + opt->sim)};
    std::string page = kViewerPage;
    const std::string marker = "/*WFSIM_DATA*/null";
    const std::size_t at = page.find(marker);
    if (at == std::string::npos) throw std::runtime_error("the viewer page lacks its data marker");
    page.replace(at, marker.size(), viewerData(data));
    writeOutputFile(opt->out, page);
    (isStandardOutput(opt->out) ? std::cerr : std::cout)
        << "wrote " << opt->out << " (" << s.agents.size() << " robots, "
        << (result ? std::to_string(result->contacts.size()) + " contacts, " : "")
        << (taskLog.empty() ? "" : std::to_string(taskLog.size()) + " tasks, ")
        << page.size() / 1024 << " KiB): open it in a browser\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli

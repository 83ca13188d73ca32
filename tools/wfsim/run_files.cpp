#include "run_files.hpp"

namespace wfsim::cli {

ShownRun loadShownRun(const InputOptions& input, const std::string& simPath, std::ostream* note) {
  ShownRun run;
  LoadedRun loaded = loadScenarioAndPlan(input, true);
  run.scenario = std::move(loaded.scenario);
  run.plan = std::move(loaded.plan);
  if (simPath.empty()) return run;
  run.result = sim::readSimResultFile(simPath, run.scenario);
  const sim::SimResult& r = *run.result;
  if (!r.delays.empty() || r.slowdown || r.stalls || !r.executed.empty()) {
    run.plan = sim::executedReference(run.plan, r);
    if (note) {
      *note << "drawing the executed motion: " << r.delays.size() << " delay(s)"
            << (r.slowdown ? " and a slowdown" : "") << " from " << simPath << "\n";
    }
  }
  return run;
}

}  // namespace wfsim::cli

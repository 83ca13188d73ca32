#include "run_files.hpp"

namespace wfsim::cli {

ShownRun loadShownRun(const std::string& scenarioPath, const std::string& planPath,
                      const std::string& simPath, std::ostream* note) {
  ShownRun run;
  run.scenario = loadScenario(scenarioPath);
  run.plan = readPlanFile(planPath);
  matchScheduleToScenario(run.plan, run.scenario, planPath);
  if (simPath.empty()) return run;
  run.result = sim::readSimResultFile(simPath, run.scenario);
  const sim::SimResult& r = *run.result;
  if (!r.delays.empty() || r.slowdown) {
    run.plan = sim::executedReference(run.plan, r);
    if (note) {
      *note << "drawing the executed motion: " << r.delays.size() << " delay(s)"
            << (r.slowdown ? " and a slowdown" : "") << " from " << simPath << "\n";
    }
  }
  return run;
}

}  // namespace wfsim::cli

// runLifelong: which planner runs, what it needs of the problem, and the metrics of a task log.

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numeric>

#include "discrete/unit_time.hpp"
#include "engines.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {

namespace lifelong {

double threadSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - (q > 0 ? 1 : 0));
  return v[k];
}

Trajectory cutAt(const Trajectory& trajectory, double t) {
  Trajectory out;
  for (const Waypoint& w : trajectory.points) {
    if (w.t >= t) break;
    out.points.push_back(w);
  }
  out.points.push_back({t, trajectory.positionAt(t)});
  return out;
}

}  // namespace lifelong

std::vector<std::string> lifelongPlannerNames() {
  return {"c-repair", "aa-repair", "c-sipp", "aa-sipp", "pibt"};
}

std::vector<std::string> lifelongSchedulerNames() {
  return {"greedy", "lorr"};
}

LifelongRun runLifelong(const Scenario& scenario, const LifelongOptions& options) {
  if (!scenario.lifelong) {
    throw InputError("the scenario", "has no 'tasks' (not a lifelong scenario)");
  }
  if (scenario.tasks.empty() && scenario.lorr) throw InputError("the problem", "has no tasks");
  const std::vector<std::string> names = lifelongPlannerNames();
  if (std::find(names.begin(), names.end(), options.planner) == names.end()) {
    throw InputError("--algo", "unknown lifelong planner '" + options.planner +
                                   "' (one of c-repair, aa-repair, c-sipp, aa-sipp, pibt)");
  }
  if (options.planner == "pibt") {
    const std::string problem = discrete::checkAgents(scenario, "lifelong PIBT");
    if (!problem.empty()) throw InputError("the scenario", problem);
    return lifelong::runPibt(scenario, options);
  }
  return lifelong::runTokenPassing(scenario, options);
}

LifelongMetrics lifelongMetrics(const Scenario& s, const std::vector<TaskRecord>& log) {
  LifelongMetrics m;
  m.tasks = static_cast<long long>(log.size());
  std::vector<double> service, plan;
  for (const TaskRecord& r : log) {
    if (!finished(s, r)) continue;
    ++m.delivered;
    service.push_back(r.reached.back() - r.released);
    plan.push_back(r.planSeconds);
    m.makespan = std::max(m.makespan, r.reached.back());
  }
  if (!service.empty()) {
    m.serviceMean = std::accumulate(service.begin(), service.end(), 0.0) / service.size();
    m.planMean = std::accumulate(plan.begin(), plan.end(), 0.0) / plan.size();
  }
  m.serviceP95 = lifelong::quantile(service, 0.95);
  m.planP99 = lifelong::quantile(plan, 0.99);
  m.throughput = m.makespan > 0.0 ? 100.0 * m.delivered / m.makespan : 0.0;
  return m;
}

}  // namespace wfsim

// The LoRR output JSON of a lifelong PIBT run, in the form of the start kit's 2024 output
// (MAPF-Competition/PlanViz example/warehouse_small_2024.json) with action model "MAPF": PlanViz
// moves a robot with `U` to row + 1, `D` to row - 1, `L` to col - 1, `R` to col + 1.

#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim {

namespace {

// The action from cell a to cell b, one step apart.
char actionOf(Cell a, Cell b) {
  if (b.y == a.y + 1 && b.x == a.x) return 'U';
  if (b.y == a.y - 1 && b.x == a.x) return 'D';
  if (b.x == a.x - 1 && b.y == a.y) return 'L';
  if (b.x == a.x + 1 && b.y == a.y) return 'R';
  if (a == b) return 'W';
  throw InputError("--lorr-output", "a robot moves from " + toString(a) + " to " + toString(b) +
                                        " in one step, not a LoRR action");
}

Cell cellAt(const Vec2& p) {
  return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
}

}  // namespace

void writeLorrOutput(std::ostream& out, const Scenario& s, const LifelongRun& run) {
  const long long steps = run.metrics.steps;
  const double step = s.agents.empty() ? 1.0 : 1.0 / s.agents.front().speed;
  out << "{\n\"actionModel\": \"MAPF\",\n\"AllValid\": \"Yes\",\n\"version\": \"2024 LoRR\",\n"
      << "\"producer\": \"wfsim lifelong --algo pibt\",\n\"teamSize\": " << s.agents.size()
      << ",\n\"start\": [";
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    out << (i ? "," : "") << "[" << s.agents[i].start.y << "," << s.agents[i].start.x << ",\"E\"]";
  }
  long long sumOfCost = 0;
  for (const TaskRecord& r : run.log) {
    if (r.robot < 0) continue;
    const double end = finished(s, r) ? r.reached.back() : static_cast<double>(steps) * step;
    sumOfCost += std::llround((end - r.assigned) / step);
  }
  out << "],\n\"numTaskFinished\": " << run.metrics.delivered << ",\n\"sumOfCost\": " << sumOfCost
      << ",\n\"makespan\": " << steps << ",\n\"actualPaths\": [";
  std::string paths;
  for (std::size_t i = 0; i < run.plan.schedule.size(); ++i) {
    const Trajectory& tr = run.plan.schedule[i].trajectory;
    std::string actions;
    actions.reserve(static_cast<std::size_t>(2 * steps));
    Cell at = cellAt(tr.positionAt(0.0));
    // Waypoints fall on whole steps: each piece between two is a run of one action.
    for (std::size_t k = 1; k < tr.points.size(); ++k) {
      const Waypoint& a = tr.points[k - 1];
      const Waypoint& b = tr.points[k];
      const long long n = std::llround((b.t - a.t) / step);
      const Cell to = cellAt(b.p);
      const Cell next = n > 0 ? cellAt(a.p + (b.p - a.p) / static_cast<double>(n)) : at;
      const char act = actionOf(at, next);
      for (long long q = 0; q < n; ++q) {
        if (!actions.empty()) actions += ',';
        actions += act;
      }
      at = to;
    }
    for (long long q = std::llround(tr.endTime() / step); q < steps; ++q) {
      if (!actions.empty()) actions += ',';
      actions += 'W';
    }
    paths += (i ? ",\"" : "\"") + actions + "\"";
  }
  out << paths << "],\n\"plannerPaths\": [" << paths << "],\n\"plannerTimes\": [";
  for (std::size_t k = 0; k < run.stepSeconds.size(); ++k) {
    out << (k ? "," : "") << yamlutil::formatNumber(run.stepSeconds[k]);
  }
  out << "],\n\"errors\": [],\n\"scheduleErrors\": [],\n\"numPlannerErrors\": 0,\n"
      << "\"numScheduleErrors\": 0,\n\"numEntryTimeouts\": 0,\n";
  // The schedule as the start kit records it: a task given at planning step t is recorded at
  // t + 1, when the robots have made that step's move.
  std::vector<std::string> schedule(s.agents.size());
  std::vector<std::tuple<long long, int, int, int>> events;
  for (std::size_t id = 0; id < run.log.size(); ++id) {
    const TaskRecord& r = run.log[id];
    if (r.robot < 0) continue;
    std::string& line = schedule[static_cast<std::size_t>(r.robot)];
    line += (line.empty() ? "" : ",") + std::to_string(std::llround(r.assigned / step) + 1) + ":" +
            std::to_string(id);
    for (std::size_t k = 0; k < r.reached.size(); ++k) {
      events.emplace_back(std::llround(r.reached[k] / step), r.robot, static_cast<int>(id),
                          static_cast<int>(k + 1));
    }
  }
  // A robot's tasks in the order it took them (the log is by task id).
  for (std::string& line : schedule) {
    std::vector<std::pair<long long, std::string>> items;
    std::size_t from = 0;
    while (from < line.size()) {
      std::size_t to = line.find(',', from);
      if (to == std::string::npos) to = line.size();
      const std::string item = line.substr(from, to - from);
      items.push_back({std::stoll(item.substr(0, item.find(':'))), item});
      from = to + 1;
    }
    std::stable_sort(items.begin(), items.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    line.clear();
    for (const auto& item : items) line += (line.empty() ? "" : ",") + item.second;
  }
  std::string schedules;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    schedules += (i ? ",\"" : "\"") + schedule[i] + "\"";
  }
  out << "\"actualSchedule\": [" << schedules << "],\n\"plannerSchedule\": [" << schedules
      << "],\n\"events\": [";
  std::sort(events.begin(), events.end());
  for (std::size_t k = 0; k < events.size(); ++k) {
    const auto& [t, robot, id, errand] = events[k];
    out << (k ? "," : "") << "[" << t << "," << robot << "," << id << "," << errand << "]";
  }
  out << "],\n\"tasks\": [";
  for (std::size_t id = 0; id < run.log.size(); ++id) {
    const TaskRecord& r = run.log[id];
    out << (id ? "," : "") << "[" << id << "," << std::llround(std::max(0.0, r.released) / step)
        << ",[";
    const Task& t = taskOf(s, r);
    for (std::size_t k = 0; k < t.errands.size(); ++k) {
      out << (k ? "," : "") << t.errands[k].y << "," << t.errands[k].x;
    }
    out << "]]";
  }
  out << "]\n}\n";
}

}  // namespace wfsim

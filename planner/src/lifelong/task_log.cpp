// The task log of a lifelong run, written after the plan in the same file: one line per task,
// `{id, name, release, robot, assigned, reached: [t1, ..., tk]}` (the times its errands were
// reached, in order), and the planning time where the planner times each task.

#include <algorithm>
#include <map>

#include "io/input_file.hpp"
#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim {

void writeLifelongRun(std::ostream& out, const Scenario& s, const LifelongRun& run) {
  using yamlutil::formatNumber;
  // A PIBT run's unit steps in the compact form.
  const bool unit = run.plan.stats.find("algorithm") &&
                    std::get<std::string>(*run.plan.stats.find("algorithm")) == "lifelong-pibt";
  writePlanYaml(out, run.plan, unit && !s.agents.empty() ? 1.0 / s.agents.front().speed : 0.0);
  out << (run.log.empty() ? "tasks: []\n" : "tasks:\n");
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    const TaskRecord& r = run.log[i];
    out << "  - {id: " << i << ", name: " << yamlutil::quoted(taskOf(s, r).name)
        << ", release: " << formatNumber(r.released);
    if (r.robot >= 0) {
      out << ", robot: " << yamlutil::quoted(s.agents[r.robot].name)
          << ", assigned: " << formatNumber(r.assigned) << ", reached: [";
      for (std::size_t k = 0; k < r.reached.size(); ++k) {
        out << (k ? ", " : "") << formatNumber(r.reached[k]);
      }
      out << "]";
      if (r.planSeconds > 0.0) out << ", plan_time: " << formatNumber(r.planSeconds);
    }
    out << "}\n";
  }
}

namespace {

// The run file from its top-level `tasks:` line on, after as many empty lines as came before it
// (so that messages name the file's own lines): the plan before it may be millions of waypoints,
// which a YAML tree of the whole file would hold many times over.
std::string taskLogPart(const std::string& text) {
  const std::size_t at = text.rfind("tasks:", 0) == 0 ? 0 : text.find("\ntasks:");
  if (at == std::string::npos) return text;
  const auto lines = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  return std::string(static_cast<std::size_t>(lines), '\n') + text.substr(at);
}

using namespace yamlutil;

// One record's robot and times; the task is the caller's.
void readRecord(const std::string& file, const YAML::Node& node, const std::string& who,
                const std::map<std::string, int>& robotIndex, const Task& task, TaskRecord& r) {
  const YAML::Node robot = node["robot"];
  if (!robot) return;
  const auto a = robotIndex.find(text(file, robot, "robot"));
  if (a == robotIndex.end()) {
    throw InputError(where(file, robot), "unknown robot '" + robot.Scalar() + "'");
  }
  r.robot = a->second;
  r.assigned = number(file, require(file, node, "assigned", who), "assigned");
  if (const YAML::Node reached = node["reached"]) {
    if (!reached.IsSequence() || reached.size() > task.errands.size()) {
      throw InputError(where(file, reached), "'reached' must list at most the task's " +
                                                 std::to_string(task.errands.size()) +
                                                 " errand times");
    }
    for (const YAML::Node& t : reached) r.reached.push_back(number(file, t, "reached"));
  } else {
    // Older run files: a pickup-and-delivery task's two times.
    const double pickedUp = number(file, require(file, node, "picked_up", who), "picked_up");
    const double delivered = number(file, require(file, node, "delivered", who), "delivered");
    if (pickedUp >= 0.0) r.reached.push_back(pickedUp);
    if (delivered >= 0.0) r.reached.push_back(delivered);
  }
  if (node["plan_time"]) r.planSeconds = number(file, node["plan_time"], "plan_time");
}

}  // namespace

std::vector<TaskRecord> readTaskLog(const std::filesystem::path& path, const Scenario& s) {
  const std::string file = path.string();
  const YAML::Node root = loadText(taskLogPart(readRegularFile(path, kMaxYamlBytes)), file);
  std::vector<TaskRecord> log;
  const YAML::Node tasks = root.IsMap() ? root["tasks"] : YAML::Node();
  if (!tasks) return log;
  std::map<std::string, int> taskIndex, robotIndex;
  for (std::size_t i = 0; i < s.tasks.size(); ++i) taskIndex[s.tasks[i].name] = static_cast<int>(i);
  for (std::size_t i = 0; i < s.agents.size(); ++i)
    robotIndex[s.agents[i].name] = static_cast<int>(i);
  auto taskNamed = [&](const YAML::Node& key) {
    const std::string name = keyText(file, key);
    const auto t = taskIndex.find(name);
    if (t == taskIndex.end()) throw InputError(where(file, key), "unknown task '" + name + "'");
    return t->second;
  };
  if (tasks.IsMap()) {  // older run files: records by task name, in scenario order
    log.assign(s.tasks.size(), {});
    for (std::size_t i = 0; i < s.tasks.size(); ++i) {
      log[i].task = static_cast<int>(i);
      log[i].released = s.tasks[i].release;
    }
    for (const auto& kv : tasks) {
      const int t = taskNamed(kv.first);
      if (!kv.second.IsMap())
        throw InputError(where(file, kv.second), "a task record must be a mapping");
      readRecord(file, kv.second, "task '" + s.tasks[t].name + "'", robotIndex, s.tasks[t], log[t]);
    }
    return log;
  }
  if (!tasks.IsSequence()) throw InputError(where(file, tasks), "'tasks' must be a list");
  for (const YAML::Node& node : tasks) {
    if (!node.IsMap()) throw InputError(where(file, node), "a task record must be a mapping");
    const long long id = integer<long long>(file, require(file, node, "id", "a task record"), "id");
    if (id != static_cast<long long>(log.size())) {
      throw InputError(where(file, node), "task ids must run 0, 1, 2, ...; expected " +
                                              std::to_string(log.size()) + ", got " +
                                              std::to_string(id));
    }
    TaskRecord r;
    r.task = taskNamed(require(file, node, "name", "a task record"));
    r.released = number(file, require(file, node, "release", "a task record"), "release");
    readRecord(file, node, "task " + std::to_string(id), robotIndex, s.tasks[r.task], r);
    log.push_back(std::move(r));
  }
  return log;
}

}  // namespace wfsim

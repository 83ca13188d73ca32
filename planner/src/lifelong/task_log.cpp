// The task log of a lifelong run, written after the plan in the same file.

#include <algorithm>
#include <map>

#include "io/input_file.hpp"
#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim {

void writeLifelongRun(std::ostream& out, const Scenario& s, const LifelongRun& run) {
  writePlanYaml(out, run.plan);
  out << (run.log.empty() ? "tasks: {}\n" : "tasks:\n");
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    const TaskRecord& r = run.log[i];
    out << yamlutil::mappingKey("  ", s.tasks[i].name)
        << " {release: " << yamlutil::formatNumber(s.tasks[i].release);
    if (r.robot >= 0) {
      out << ", robot: " << yamlutil::quoted(s.agents[r.robot].name)
          << ", assigned: " << yamlutil::formatNumber(r.assigned)
          << ", picked_up: " << yamlutil::formatNumber(r.pickedUp)
          << ", delivered: " << yamlutil::formatNumber(r.delivered)
          << ", plan_time: " << yamlutil::formatNumber(r.planSeconds);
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

}  // namespace

std::vector<TaskRecord> readTaskLog(const std::filesystem::path& path, const Scenario& s) {
  using namespace yamlutil;
  const std::string file = path.string();
  const YAML::Node root = loadText(taskLogPart(readRegularFile(path, kMaxYamlBytes)), file);
  std::vector<TaskRecord> log;
  const YAML::Node tasks = root.IsMap() ? root["tasks"] : YAML::Node();
  if (!tasks) return log;
  if (!tasks.IsMap())
    throw InputError(where(file, tasks), "'tasks' must map task names to records");
  std::map<std::string, int> taskIndex, robotIndex;
  for (std::size_t i = 0; i < s.tasks.size(); ++i) taskIndex[s.tasks[i].name] = static_cast<int>(i);
  for (std::size_t i = 0; i < s.agents.size(); ++i)
    robotIndex[s.agents[i].name] = static_cast<int>(i);
  log.assign(s.tasks.size(), {});
  for (const auto& kv : tasks) {
    const std::string name = keyText(file, kv.first);
    const auto t = taskIndex.find(name);
    if (t == taskIndex.end())
      throw InputError(where(file, kv.first), "unknown task '" + name + "'");
    if (!kv.second.IsMap())
      throw InputError(where(file, kv.second), "a task record must be a mapping");
    TaskRecord& r = log[t->second];
    if (const YAML::Node robot = kv.second["robot"]) {
      const auto a = robotIndex.find(text(file, robot, "robot"));
      if (a == robotIndex.end())
        throw InputError(where(file, robot), "unknown robot '" + robot.Scalar() + "'");
      r.robot = a->second;
      r.assigned = number(file, require(file, kv.second, "assigned", name), "assigned");
      r.pickedUp = number(file, require(file, kv.second, "picked_up", name), "picked_up");
      r.delivered = number(file, require(file, kv.second, "delivered", name), "delivered");
      if (kv.second["plan_time"]) r.planSeconds = number(file, kv.second["plan_time"], "plan_time");
    }
  }
  return log;
}

}  // namespace wfsim

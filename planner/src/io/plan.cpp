#include "wfsim/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "io/input_file.hpp"
#include "io/schedule_lines.hpp"
#include "io/unit_steps.hpp"
#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/output_file.hpp"

namespace wfsim {

void Statistics::set(const std::string& key, StatValue value) {
  for (auto& item : items_) {
    if (item.first == key) {
      item.second = std::move(value);
      return;
    }
  }
  items_.emplace_back(key, std::move(value));
}

const StatValue* Statistics::find(const std::string& key) const {
  for (const auto& item : items_) {
    if (item.first == key) return &item.second;
  }
  return nullptr;
}

double Statistics::number(const std::string& key, double fallback) const {
  const StatValue* v = find(key);
  if (!v) return fallback;
  if (const double* d = std::get_if<double>(v)) return *d;
  if (const long long* i = std::get_if<long long>(v)) return static_cast<double>(*i);
  if (const bool* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
  return fallback;
}

double flowtimeOf(const Plan& plan) {
  double sum = 0.0;
  for (const AgentPlan& a : plan.schedule) sum += a.trajectory.arrivalTime();
  return sum;
}

double makespanOf(const Plan& plan) {
  double m = 0.0;
  for (const AgentPlan& a : plan.schedule) m = std::max(m, a.trajectory.arrivalTime());
  return m;
}

void fillCommonStatistics(Plan& plan, const Scenario& scenario, const std::string& algorithm,
                          bool solved, double runtimeSeconds, const LowerBounds* known,
                          const LowerBounds* anyAngle) {
  const LowerBounds lb = known ? *known : lowerBounds(scenario);
  Statistics stats;
  stats.set("algorithm", algorithm);
  stats.set("solved", solved);
  stats.set("agents", static_cast<long long>(scenario.agents.size()));
  stats.set("runtime", runtimeSeconds);
  const double flowtime = solved ? flowtimeOf(plan) : 0.0;
  const double makespan = solved ? makespanOf(plan) : 0.0;
  stats.set("flowtime", flowtime);
  stats.set("makespan", makespan);
  auto bounds = [&](const LowerBounds& b, const std::string& suffix) {
    stats.set("lb_flowtime" + suffix, b.flowtime);
    stats.set("lb_makespan" + suffix, b.makespan);
    stats.set("flowtime_ratio" + suffix, b.flowtime > 0.0 ? flowtime / b.flowtime : 1.0);
    stats.set("makespan_ratio" + suffix, b.makespan > 0.0 ? makespan / b.makespan : 1.0);
  };
  bounds(lb, "");
  if (anyAngle) bounds(*anyAngle, "_any_angle");
  // Keep whatever the planner recorded beyond the common figures.
  for (const auto& [key, value] : plan.stats.items()) {
    if (!stats.find(key)) stats.set(key, value);
  }
  plan.stats = std::move(stats);
}

namespace {

using yamlutil::formatNumber;

std::string quoteIfNeeded(const std::string& s) {
  return yamlutil::quoted(s);
}

void writeStats(std::ostream& out, const Statistics& stats, const std::string& indent) {
  for (const auto& [key, value] : stats.items()) {
    out << indent << key << ": ";
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) {
            out << (v ? "true" : "false");
          } else if constexpr (std::is_same_v<T, long long>) {
            out << v;
          } else if constexpr (std::is_same_v<T, double>) {
            out << formatNumber(v);
          } else {
            out << quoteIfNeeded(v);
          }
        },
        value);
    out << "\n";
  }
}

StatValue parseScalar(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted
  if (s == "true") return true;
  if (s == "false") return false;
  long long i = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (ec == std::errc() && p == s.data() + s.size()) return i;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return s;
  }
}

}  // namespace

void checkTimeRange(const Plan& plan) {
  for (const AgentPlan& a : plan.schedule) {
    for (const Waypoint& w : a.trajectory.points) {
      if (!(std::abs(w.t) <= kMaxTime)) {
        throw InputError("plan", "agent '" + a.name + "': " + beyondTimeRange("t", w.t));
      }
    }
  }
}

void writePlanYaml(std::ostream& out, const Plan& plan) {
  writePlanYaml(out, plan, 0.0);
}

void writePlanYaml(std::ostream& out, const Plan& plan, double unitStep) {
  checkTimeRange(plan);  // what is written reads back
  if (!plan.source.scenario.empty() || plan.source.agents > 0) {
    out << "source: {scenario: " << quoteIfNeeded(plan.source.scenario)
        << ", agents: " << plan.source.agents << "}\n";
  }
  out << (plan.stats.items().empty() ? "statistics: {}\n" : "statistics:\n");
  writeStats(out, plan.stats, "  ");
  out << (plan.schedule.empty() ? "schedule: {}\n" : "schedule:\n");
  for (const AgentPlan& a : plan.schedule) {
    if (unitStep > 0.0) {
      if (const std::optional<std::string> text = unitStepText(a.trajectory, unitStep)) {
        out << yamlutil::mappingKey("  ", a.name) << " \"" << *text << "\"\n";
        continue;
      }
    }
    out << yamlutil::mappingKey("  ", a.name) << "\n";
    for (const Waypoint& w : a.trajectory.points) {
      out << "    - {x: " << formatNumber(w.p.x()) << ", y: " << formatNumber(w.p.y())
          << ", t: " << formatNumber(w.t) << "}\n";
    }
  }
  bool anyAgentStats = false;
  for (const AgentPlan& a : plan.schedule) anyAgentStats |= !a.stats.items().empty();
  if (anyAgentStats) {
    out << "agents:\n";
    for (const AgentPlan& a : plan.schedule) {
      if (a.stats.items().empty()) continue;
      out << yamlutil::mappingKey("  ", a.name) << "\n";
      writeStats(out, a.stats, "    ");
    }
  }
}

void writePlanFile(const std::filesystem::path& path, const Plan& plan) {
  std::ostringstream text;
  writePlanYaml(text, plan);
  writeOutputFile(path, text.str());
}

Plan readPlanFile(const std::filesystem::path& path) {
  return parsePlanYaml(readRegularFile(path, yamlutil::kMaxYamlBytes), path.string());
}

namespace {

using namespace yamlutil;

PlanSource readSource(const std::string& file, const YAML::Node& source) {
  if (!source.IsMap())
    throw InputError(where(file, source), "'source' must be a mapping {scenario, agents}");
  PlanSource out;
  out.scenario = text(file, require(file, source, "scenario", "source"), "scenario");
  const YAML::Node agents = require(file, source, "agents", "source");
  out.agents = integer(file, agents, "source.agents");
  if (out.agents < 0) throw InputError(where(file, agents), "'source.agents' must be 0 or more");
  return out;
}

// The scalar entries of a mapping; others are skipped.
void readStats(const std::string& file, const YAML::Node& map, Statistics& into) {
  for (const auto& kv : map) {
    if (kv.second.IsScalar()) into.set(keyText(file, kv.first), parseScalar(kv.second));
  }
}

Trajectory readWaypoints(const std::string& file, const YAML::Node& list, const std::string& name) {
  if (list.IsScalar()) {  // the compact form of unit steps (lifelong PIBT runs)
    if (std::optional<Trajectory> tr = parseUnitSteps(list.Scalar())) return std::move(*tr);
    throw InputError(where(file, list), "agent '" + name +
                                            "' is neither a list of {x, y, t} nor 'steps of T "
                                            "from X,Y: MOVES'");
  }
  if (!list.IsSequence() || list.size() == 0) {
    throw InputError(where(file, list), "agent '" + name + "' needs a non-empty list of {x, y, t}");
  }
  Trajectory tr;
  const std::string ctx = "a waypoint of '" + name + "'";
  for (const YAML::Node& w : list) {
    Waypoint p;
    p.p = Vec2(number(file, require(file, w, "x", ctx), "x"),
               number(file, require(file, w, "y", ctx), "y"));
    const YAML::Node t = require(file, w, "t", ctx);
    p.t = number(file, t, "t");
    if (!(std::abs(p.t) <= kMaxTime)) {
      throw InputError(where(file, t), beyondTimeRange("'t'", p.t));
    }
    for (const auto& kv : w) {
      const std::string key = keyText(file, kv.first);
      if (key != "x" && key != "y" && key != "t") {
        throw InputError(where(file, kv.first), "unknown waypoint key '" + key + "' in " + ctx);
      }
    }
    tr.points.push_back(p);
  }
  return tr;
}

// The schedule; an agent whose waypoint lines were read beforehand (`lines`, may be null) has no
// value in the tree and takes them. False when not every agent of `lines` was found as a key of
// the schedule: then the lines were not what they seemed, and the caller reads the whole text.
bool readSchedule(const std::string& file, const YAML::Node& root, ScheduleLines* lines,
                  Plan& plan) {
  const YAML::Node schedule = require(file, root, "schedule", "the plan");
  if (!schedule.IsMap())
    throw InputError(where(file, schedule), "'schedule' must map agent names to waypoints");
  std::size_t taken = 0;
  for (const auto& kv : schedule) {
    AgentPlan a;
    a.name = keyText(file, kv.first);
    std::vector<Waypoint>* cut = nullptr;
    if (lines && kv.second.IsNull()) {
      const auto it = lines->byKeyLine.find(kv.first.Mark().line);
      if (it != lines->byKeyLine.end()) cut = &it->second;
    }
    if (cut) {
      a.trajectory.points = std::move(*cut);
      ++taken;
    } else {
      a.trajectory = readWaypoints(file, kv.second, a.name);
    }
    plan.schedule.push_back(std::move(a));
  }
  return !lines || taken == lines->byKeyLine.size();
}

// The plan from its YAML tree (with `lines`, from the text they were cut from); nothing when
// readSchedule says the text must be read whole.
std::optional<Plan> planFromTree(const std::string& file, const YAML::Node& root,
                                 ScheduleLines* lines) {
  if (!root.IsMap()) throw InputError(file, "the plan is not a YAML mapping");
  Plan plan;
  if (const YAML::Node source = root["source"]) plan.source = readSource(file, source);
  if (const YAML::Node stats = root["statistics"]) {
    if (!stats.IsMap()) throw InputError(where(file, stats), "'statistics' must be a mapping");
    readStats(file, stats, plan.stats);
  }
  if (!readSchedule(file, root, lines, plan)) return std::nullopt;
  if (const YAML::Node agents = root["agents"]; agents && agents.IsMap()) {
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < plan.schedule.size(); ++i) index.emplace(plan.schedule[i].name, i);
    for (const auto& kv : agents) {
      const auto it = index.find(keyText(file, kv.first));
      if (it != index.end() && kv.second.IsMap())
        readStats(file, kv.second, plan.schedule[it->second].stats);
    }
  }
  return plan;
}

}  // namespace

Plan parsePlanYamlTree(const std::string& yamlText, const std::string& file) {
  return *planFromTree(file, loadText(yamlText, file), nullptr);
}

Plan parsePlanYaml(const std::string& yamlText, const std::string& file) {
  return readLinesOrTree<Plan>(
      [&]() -> std::optional<Plan> {
        std::optional<ScheduleLines> lines = splitScheduleLines(yamlText);
        if (!lines) return std::nullopt;
        return planFromTree(file, loadText(lines->rest, file), &*lines);
      },
      [&] { return parsePlanYamlTree(yamlText, file); });
}

void matchScheduleToScenario(Plan& plan, const Scenario& scenario, const std::string& where) {
  std::map<std::string, std::size_t> byName;
  for (std::size_t i = 0; i < plan.schedule.size(); ++i) {
    if (!byName.emplace(plan.schedule[i].name, i).second) {
      throw InputError(where,
                       "agent '" + plan.schedule[i].name + "' appears twice in the schedule");
    }
  }
  std::vector<AgentPlan> ordered;
  for (const Agent& a : scenario.agents) {
    auto it = byName.find(a.name);
    if (it == byName.end()) throw InputError(where, "the schedule has no agent '" + a.name + "'");
    ordered.push_back(std::move(plan.schedule[it->second]));
    byName.erase(it);
  }
  if (!byName.empty()) {
    throw InputError(where, "the schedule names agent '" + byName.begin()->first +
                                "', which the scenario lacks");
  }
  plan.schedule = std::move(ordered);
}

}  // namespace wfsim

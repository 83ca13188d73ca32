#include "wfsim/scenario.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "io/input_file.hpp"
#include "io/schedule_lines.hpp"
#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lorr.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim {

namespace {

using namespace yamlutil;

Cell parseCell(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 2) {
    throw InputError(where(file, node), "'" + field + "' must be [x, y]");
  }
  return {integer(file, node[0], field + " x"), integer(file, node[1], field + " y")};
}

GridMap parseInlineMap(const std::string& file, const YAML::Node& node) {
  const YAML::Node dims = require(file, node, "dimensions", "map");
  if (!dims.IsSequence() || dims.size() != 2) {
    throw InputError(where(file, dims), "'dimensions' must be [width, height]");
  }
  const int w = integer(file, dims[0], "dimensions width");
  const int h = integer(file, dims[1], "dimensions height");
  if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide ||
      static_cast<long long>(w) * h > kMaxCells) {
    throw InputError(where(file, dims), "'dimensions' out of range");
  }
  GridMap map(w, h);
  if (const YAML::Node obstacles = node["obstacles"]) {
    if (!obstacles.IsSequence())
      throw InputError(where(file, obstacles), "'obstacles' must be a list");
    for (const YAML::Node& o : obstacles) {
      const Cell c = parseCell(file, o, "obstacle");
      if (!map.inBounds(c)) throw InputError(where(file, o), "obstacle out of bounds");
      map.setBlocked(c, true);
    }
  }
  return map;
}

double positive(const std::string& file, const YAML::Node& node, const std::string& field) {
  const double v = number(file, node, field);
  if (v <= 0.0) throw InputError(where(file, node), "'" + field + "' must be positive");
  return v;
}

std::string formatValue(double v) {
  return formatNumber(v);
}

// How messages name errand k of a task: pickup and delivery for the two of a pickup-and-delivery
// task, "errand k" otherwise.
std::string errandName(const Task& t, std::size_t k) {
  if (t.errands.size() == 2) return k == 0 ? "pickup" : "delivery";
  return "errand " + std::to_string(k);
}

// The `tasks` and `parking` sections of a lifelong scenario.
void parseTasks(const std::string& file, const YAML::Node& root, Scenario& s) {
  const YAML::Node tasks = root["tasks"];
  if (!tasks.IsSequence()) throw InputError(where(file, tasks), "'tasks' must be a list");
  for (const YAML::Node& t : tasks) {
    if (!t.IsMap()) throw InputError(where(file, t), "a task must be a mapping");
    Task task;
    task.name = t["name"] ? text(file, t["name"], "name") : "task" + std::to_string(s.tasks.size());
    const std::string who = "task '" + task.name + "'";
    task.release = number(file, require(file, t, "release", who), who + " release");
    if (task.release < 0.0) {
      throw InputError(where(file, t["release"]), "'" + who + " release' must not be negative");
    }
    if (task.release > kMaxTime) {
      throw InputError(where(file, t["release"]),
                       beyondTimeRange("'" + who + " release'", task.release));
    }
    // Either a pickup and a delivery or a list of errands (a task of several stops).
    if (const YAML::Node errands = t["errands"]) {
      if (t["pickup"] || t["delivery"]) {
        throw InputError(where(file, errands), who + " has 'errands' and a pickup or delivery");
      }
      if (!errands.IsSequence() || errands.size() == 0) {
        throw InputError(where(file, errands), "'" + who + " errands' must be a non-empty list");
      }
      for (const YAML::Node& e : errands) {
        task.errands.push_back(parseCell(file, e, who + " errand"));
      }
    } else {
      task.errands = {parseCell(file, require(file, t, "pickup", who), who + " pickup"),
                      parseCell(file, require(file, t, "delivery", who), who + " delivery")};
    }
    for (const auto& kv : t) {
      const std::string key = keyText(file, kv.first);
      if (key != "name" && key != "release" && key != "pickup" && key != "delivery" &&
          key != "errands") {
        throw InputError(where(file, kv.first), "unknown task key '" + key + "'");
      }
    }
    s.tasks.push_back(task);
  }
  if (const YAML::Node parking = root["parking"]) {
    if (!parking.IsSequence()) throw InputError(where(file, parking), "'parking' must be a list");
    for (const YAML::Node& c : parking) s.parking.push_back(parseCell(file, c, "parking"));
  } else {
    for (const Agent& a : s.agents) s.parking.push_back(a.start);
  }
  std::set<std::string> names;
  for (const Task& t : s.tasks) {
    if (!names.insert(t.name).second)
      throw InputError(file, "duplicate task name '" + t.name + "'");
  }
}

// One agent of the tree's 'agents' list; `radius` and `speed` are the scenario's defaults.
Agent parseAgent(const std::string& file, const YAML::Node& a, const Scenario& s, double radius,
                 double speed) {
  if (!a.IsMap()) throw InputError(where(file, a), "an agent must be a mapping");
  Agent agent;
  agent.name =
      a["name"] ? text(file, a["name"], "name") : "agent" + std::to_string(s.agents.size());
  agent.start = parseCell(file, require(file, a, "start", "agent '" + agent.name + "'"), "start");
  // A lifelong robot has no goal of its own: its tasks give it one after another.
  agent.goal =
      s.lifelong && !a["goal"]
          ? agent.start
          : parseCell(file, require(file, a, "goal", "agent '" + agent.name + "'"), "goal");
  agent.radius = a["radius"] ? positive(file, a["radius"], "radius") : radius;
  agent.speed = a["speed"] ? positive(file, a["speed"], "speed") : speed;
  for (const auto& kv : a) {
    const std::string key = keyText(file, kv.first);
    if (key != "name" && key != "start" && key != "goal" && key != "radius" && key != "speed") {
      throw InputError(where(file, kv.first), "unknown agent key '" + key + "'");
    }
  }
  return agent;
}

// The agent of a line the line reader took, with the scenario's defaults; nothing when a value
// is one the tree refuses.
std::optional<Agent> agentOf(const AgentLine& line, double radius, double speed) {
  Agent agent;
  agent.name = line.name;
  agent.start = line.start;
  agent.goal = line.goal;
  agent.radius = line.radius.value_or(radius);
  agent.speed = line.speed.value_or(speed);
  if (agent.radius <= 0.0 || agent.speed <= 0.0) return std::nullopt;
  return agent;
}

// The scenario from its YAML tree; with `lines`, the tree's 'agents' has no value and the agents
// are theirs. Nothing when the lines are not where the tree's 'agents' is: then the caller reads
// the whole text.
std::optional<Scenario> scenarioFromTree(const YAML::Node& root, const std::filesystem::path& path,
                                         const AgentLines* lines) {
  const std::string file = path.string();
  if (!root.IsMap()) throw InputError(file, "the scenario is not a YAML mapping");
  Scenario s;
  const YAML::Node mapNode = require(file, root, "map", "the scenario");
  if (mapNode.IsScalar()) {
    if (mapNode.Scalar().empty()) throw InputError(where(file, mapNode), "'map' names no file");
    s.mapFile = mapNode.Scalar();
    s.map = loadMovingAiMap(path.parent_path() / s.mapFile);
  } else if (mapNode.IsMap()) {
    s.map = parseInlineMap(file, mapNode);
  } else {
    throw InputError(where(file, mapNode), "'map' must be a file name or {dimensions, obstacles}");
  }
  double radius = kDefaultRadius, speed = kDefaultSpeed;
  if (root["radius"]) radius = positive(file, root["radius"], "radius");
  if (root["speed"]) speed = positive(file, root["speed"], "speed");
  int agentsLine = -1;
  for (const auto& kv : root) {
    const std::string key = keyText(file, kv.first);
    if (key != "map" && key != "radius" && key != "speed" && key != "agents" && key != "tasks" &&
        key != "parking") {
      throw InputError(where(file, kv.first), "unknown key '" + key + "'");
    }
    if (key == "agents") agentsLine = kv.first.Mark().line;
  }
  s.lifelong = static_cast<bool>(root["tasks"]);
  if (root["parking"] && !s.lifelong) {
    throw InputError(where(file, root["parking"]), "'parking' needs 'tasks' (a lifelong scenario)");
  }
  const YAML::Node agents = require(file, root, "agents", "the scenario");
  if (lines) {
    if (!agents.IsNull() || agentsLine != lines->headerLine) return std::nullopt;
    for (const AgentLine& line : lines->agents) {
      std::optional<Agent> agent = agentOf(line, radius, speed);
      if (!agent) return std::nullopt;
      s.agents.push_back(std::move(*agent));
    }
  } else {
    if (!agents.IsSequence()) throw InputError(where(file, agents), "'agents' must be a list");
    for (const YAML::Node& a : agents) s.agents.push_back(parseAgent(file, a, s, radius, speed));
  }
  std::set<std::string> names;
  for (const Agent& a : s.agents) {
    if (!names.insert(a.name).second)
      throw InputError(file, "duplicate agent name '" + a.name + "'");
  }
  if (s.lifelong) parseTasks(file, root, s);
  checkScenario(s, file);
  if (s.lifelong) checkTasks(s, file);
  return s;
}

}  // namespace

Scenario loadScenarioYaml(const std::filesystem::path& path) {
  return parseScenarioYaml(readRegularFile(path, kMaxYamlBytes), path);
}

Scenario parseScenarioYamlTree(const std::string& yamlText, const std::filesystem::path& path) {
  return *scenarioFromTree(loadText(yamlText, path.string()), path, nullptr);
}

Scenario parseScenarioYaml(const std::string& yamlText, const std::filesystem::path& path) {
  return readLinesOrTree<Scenario>(
      [&]() -> std::optional<Scenario> {
        std::optional<AgentLines> lines = splitAgentLines(yamlText);
        if (!lines) return std::nullopt;
        return scenarioFromTree(loadText(lines->rest, path.string()), path, &*lines);
      },
      [&] { return parseScenarioYamlTree(yamlText, path); });
}

namespace {

// "version 1" (or "version 1.0"): the word, blanks, a version number.
bool isScenVersionLine(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::size_t blanks = line.find_first_not_of(" \t", 7);
  if (line.rfind("version", 0) != 0 || blanks == 7 || blanks == std::string::npos) return false;
  const std::size_t end = line.find_last_not_of(" \t") + 1;
  const std::string number = line.substr(blanks, end - blanks);
  const std::size_t dot = number.find('.');
  const auto digits = [](const std::string& d) {
    return !d.empty() && d.find_first_not_of("0123456789") == std::string::npos;
  };
  return digits(number.substr(0, dot)) &&
         (dot == std::string::npos || digits(number.substr(dot + 1)));
}

}  // namespace

Scenario parseMovingAiScen(const std::string& text, const std::string& file, int agentLimit,
                           const std::function<GridMap(const std::string&)>& loadMap) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 1;
  if (!std::getline(in, line) || !isScenVersionLine(line)) {
    throw InputError(file + ":1", "expected 'version 1'");
  }
  Scenario s;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (agentLimit > 0 && static_cast<int>(s.agents.size()) == agentLimit) break;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    const std::string here = file + ":" + std::to_string(lineNo);
    if (cols.size() != 9) {
      throw InputError(here,
                       "expected 9 tab-separated columns, got " + std::to_string(cols.size()));
    }
    int v[6];
    for (int k = 0; k < 6; ++k) {
      // The integer alone, as MovingAI writes it: no '+', no space (std::stoi took "+0", " 0").
      const std::string& c = cols[2 + k];
      const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v[k]);
      if (c.empty() || ec != std::errc() || end != c.data() + c.size()) {
        throw InputError(here, "column " + std::to_string(3 + k) +
                                   " is not an integer: " + quoted(cols[2 + k].substr(0, 40)));
      }
    }
    if (s.agents.empty()) {
      s.mapFile = cols[1];
      s.map = loadMap(s.mapFile);
    }
    if (v[0] != s.map.width() || v[1] != s.map.height()) {
      throw InputError(here, "map size " + std::to_string(v[0]) + "x" + std::to_string(v[1]) +
                                 " differs from the map's " + std::to_string(s.map.width()) + "x" +
                                 std::to_string(s.map.height()));
    }
    Agent a;
    a.name = "agent" + std::to_string(s.agents.size());
    a.start = {v[2], v[3]};
    a.goal = {v[4], v[5]};
    s.agents.push_back(a);
  }
  if (agentLimit > 0 && static_cast<int>(s.agents.size()) < agentLimit) {
    throw InputError(file, "asked for " + std::to_string(agentLimit) + " agents, the file holds " +
                               std::to_string(s.agents.size()));
  }
  if (s.agents.empty()) throw InputError(file, "no agents");
  checkScenario(s, file);
  return s;
}

Scenario loadMovingAiScen(const std::filesystem::path& path, int agentLimit,
                          const std::filesystem::path& mapOverride) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(file, "cannot open the scenario file");
  const std::string text = readRegularFile(path, kMaxYamlBytes);
  return parseMovingAiScen(text, file, agentLimit, [&](const std::string& column) {
    if (!mapOverride.empty()) return loadMovingAiMap(mapOverride);
    if (column.empty()) {
      throw InputError(file, "the map column names no file (--map FILE names one)");
    }
    const std::filesystem::path beside = path.parent_path() / column;
    if (!std::filesystem::exists(beside, ec)) {
      throw InputError(beside.string(),
                       "cannot open the map file (the .scen's map column, taken relative to the "
                       ".scen; --map FILE names another)");
    }
    return loadMovingAiMap(beside);
  });
}

void writeMovingAiScen(std::ostream& out, const Scenario& s, const std::string& mapColumn,
                       const std::string& where) {
  if (s.lifelong) throw InputError(where, "holds no tasks: write a lifelong scenario as YAML");
  if (mapColumn.empty() || mapColumn.find_first_of("\t\n\r") != std::string::npos) {
    throw InputError(where, "the map column must be a file name without tabs or line breaks");
  }
  GridDistance distance(s.map);
  out << "version 1\n";
  for (const Agent& a : s.agents) {
    if (a.radius != kDefaultRadius || a.speed != kDefaultSpeed) {
      throw InputError(
          where, "agent '" + a.name + "' has its own radius or speed, which a .scen cannot hold");
    }
    const int length = distance(a.start, a.goal);
    if (length < 0) {
      throw InputError(where, "agent '" + a.name + "': its goal cannot be reached");
    }
    out << length / 4 << '\t' << mapColumn << '\t' << s.map.width() << '\t' << s.map.height()
        << '\t' << a.start.x << '\t' << a.start.y << '\t' << a.goal.x << '\t' << a.goal.y << '\t'
        << length << '\n';
  }
}

Scenario loadScenario(const std::filesystem::path& path, int agentLimit,
                      const std::filesystem::path& mapOverride) {
  const std::string ext = path.extension().string();
  if (ext == ".scen") return loadMovingAiScen(path, agentLimit, mapOverride);
  if (!mapOverride.empty()) {
    throw InputError("--map", "applies to a .scen; a scenario YAML names its map itself");
  }
  Scenario s = ext == ".json" ? loadLorrProblem(path) : loadScenarioYaml(path);
  if (agentLimit > 0) {
    if (static_cast<int>(s.agents.size()) < agentLimit) {
      throw InputError(path.string(), "asked for " + std::to_string(agentLimit) +
                                          " agents, the file holds " +
                                          std::to_string(s.agents.size()));
    }
    s.agents.resize(agentLimit);
    if (s.lorr) s.parking.resize(agentLimit);  // a LoRR problem's parking is its starts
  }
  return s;
}

void checkScenario(const Scenario& s, const std::string& where) {
  std::map<Cell, int> starts, goals;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const Agent& a = s.agents[i];
    const std::string who = "agent '" + a.name + "'";
    for (const auto& [cell, what] : {std::pair{a.start, "start"}, std::pair{a.goal, "goal"}}) {
      if (!s.map.inBounds(cell))
        throw InputError(where, who + " " + what + " " + toString(cell) + " is out of bounds");
      if (s.map.blocked(cell))
        throw InputError(where, who + " " + what + " " + toString(cell) + " is on a blocked cell");
    }
    if (!(a.radius > 0.0) || !(a.speed > 0.0))
      throw InputError(where, who + " needs a positive radius and speed");
    // Bounds of the model: a disc that fits the map, and times that stay far from overflowing
    // for any path on a map of kMaxCells.
    if (!(a.radius <= std::max(s.map.width(), s.map.height()))) {
      throw InputError(where,
                       who + " has radius " + formatValue(a.radius) + ", wider than the map");
    }
    if (!(a.speed >= kMinSpeed && a.speed <= kMaxSpeed)) {
      throw InputError(where, who + " has speed " + formatValue(a.speed) + ", outside [" +
                                  formatValue(kMinSpeed) + ", " + formatValue(kMaxSpeed) + "]");
    }
    if (!starts.emplace(a.start, static_cast<int>(i)).second) {
      throw InputError(where, who + " start " + toString(a.start) + " duplicates agent '" +
                                  s.agents[starts[a.start]].name + "'");
    }
    if (!goals.emplace(a.goal, static_cast<int>(i)).second) {
      throw InputError(where, who + " goal " + toString(a.goal) + " duplicates agent '" +
                                  s.agents[goals[a.goal]].name + "'");
    }
  }
  // Endpoints closer than the sum of the radii: only near cells can be, so compare neighbours.
  // With large radii the neighbourhood outgrows the list, and every pair is compared instead.
  double maxRadius = 0.0;
  for (const Agent& a : s.agents) maxRadius = std::max(maxRadius, a.radius);
  auto tooClose = [&](const std::map<Cell, int>& points, const char* what) {
    auto check = [&](int i, int j, Cell ci, Cell cj) {
      const Agent& a = s.agents[i];
      const Agent& b = s.agents[j];
      if (std::hypot(ci.x - cj.x, ci.y - cj.y) < a.radius + b.radius - kContactTolerance) {
        throw InputError(where, std::string("agents '") + a.name + "' and '" + b.name + "' have " +
                                    what + "s closer than the sum of their radii");
      }
    };
    const long long reach = static_cast<long long>(std::ceil(2.0 * maxRadius + 1.0));
    if ((2 * reach + 1) * (2 * reach + 1) > static_cast<long long>(points.size())) {
      for (auto p = points.begin(); p != points.end(); ++p) {
        for (auto q = std::next(p); q != points.end(); ++q) {
          check(std::min(p->second, q->second), std::max(p->second, q->second), p->first, q->first);
        }
      }
      return;
    }
    const int r = static_cast<int>(reach);
    for (const auto& [cell, i] : points) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          auto it = points.find({cell.x + dx, cell.y + dy});
          if (it == points.end() || it->second <= i) continue;
          check(i, it->second, cell, it->first);
        }
      }
    }
  };
  tooClose(starts, "start");
  tooClose(goals, "goal");
}

void checkTasks(const Scenario& s, const std::string& where) {
  std::set<Cell> parking;
  for (const Cell& c : s.parking) {
    if (!s.map.inBounds(c) || s.map.blocked(c)) {
      throw InputError(where,
                       "parking endpoint " + toString(c) +
                           (s.map.inBounds(c) ? " is on a blocked cell" : " is out of bounds"));
    }
    if (!parking.insert(c).second)
      throw InputError(where, "parking endpoint " + toString(c) + " is listed twice");
  }
  if (parking.size() < s.agents.size()) {
    throw InputError(where, "'parking' holds " + std::to_string(parking.size()) +
                                " endpoints, fewer than the " + std::to_string(s.agents.size()) +
                                " robots");
  }
  for (const Agent& a : s.agents) {
    if (!parking.count(a.start)) {
      throw InputError(where, "agent '" + a.name + "' starts at " + toString(a.start) +
                                  ", which is not a parking endpoint");
    }
  }
  for (const Task& t : s.tasks) {
    const std::string who = "task '" + t.name + "'";
    if (!std::isfinite(t.release) || t.release < 0.0)
      throw InputError(where, who + " has release " + formatValue(t.release) + ", not a time >= 0");
    if (t.release > kMaxTime) throw InputError(where, beyondTimeRange(who + " release", t.release));
    if (t.errands.empty()) throw InputError(where, who + " has no errands");
    for (std::size_t k = 0; k < t.errands.size(); ++k) {
      const Cell cell = t.errands[k];
      const std::string what = errandName(t, k);
      if (!s.map.inBounds(cell))
        throw InputError(where, who + " " + what + " " + toString(cell) + " is out of bounds");
      if (s.map.blocked(cell))
        throw InputError(where, who + " " + what + " " + toString(cell) + " is on a blocked cell");
      if (parking.count(cell)) {
        throw InputError(where,
                         who + " " + what + " " + toString(cell) +
                             " is a parking endpoint (task and parking endpoints must differ)");
      }
      if (k > 0 && cell == t.errands[k - 1]) {
        throw InputError(
            where, t.errands.size() == 2
                       ? who + " has its pickup and delivery at the same cell " + toString(cell)
                       : who + " has errands " + std::to_string(k - 1) + " and " +
                             std::to_string(k) + " at the same cell " + toString(cell));
      }
    }
  }
}

void writeScenarioYaml(std::ostream& out, const Scenario& s) {
  if (!s.mapFile.empty()) {
    out << "map: " << quoted(s.mapFile) << "\n";
  } else {
    out << "map:\n  dimensions: [" << s.map.width() << ", " << s.map.height()
        << "]\n  obstacles: [";
    bool first = true;
    for (int y = 0; y < s.map.height(); ++y) {
      for (int x = 0; x < s.map.width(); ++x) {
        if (!s.map.blocked({x, y})) continue;
        out << (first ? "" : ", ") << "[" << x << ", " << y << "]";
        first = false;
      }
    }
    out << "]\n";
  }
  out << (s.agents.empty() ? "agents: []\n" : "agents:\n");
  for (const Agent& a : s.agents) {
    out << "  - {name: " << quoted(a.name) << ", start: [" << a.start.x << ", " << a.start.y << "]";
    if (!s.lifelong || a.goal != a.start) out << ", goal: [" << a.goal.x << ", " << a.goal.y << "]";
    if (a.radius != kDefaultRadius) out << ", radius: " << formatNumber(a.radius);
    if (a.speed != kDefaultSpeed) out << ", speed: " << formatNumber(a.speed);
    out << "}\n";
  }
  if (!s.lifelong) return;
  // The parking endpoints are written unless they are the starts, in order (as read back).
  std::vector<Cell> starts;
  for (const Agent& a : s.agents) starts.push_back(a.start);
  if (s.parking != starts) {
    out << "parking: [";
    for (std::size_t i = 0; i < s.parking.size(); ++i) {
      out << (i ? ", " : "") << "[" << s.parking[i].x << ", " << s.parking[i].y << "]";
    }
    out << "]\n";
  }
  out << (s.tasks.empty() ? "tasks: []\n" : "tasks:\n");
  for (const Task& t : s.tasks) {
    out << "  - {name: " << quoted(t.name) << ", release: " << formatNumber(t.release);
    if (t.errands.size() == 2) {
      out << ", pickup: [" << t.pickup().x << ", " << t.pickup().y << "], delivery: ["
          << t.delivery().x << ", " << t.delivery().y << "]}\n";
      continue;
    }
    out << ", errands: [";
    for (std::size_t k = 0; k < t.errands.size(); ++k) {
      out << (k ? ", " : "") << "[" << t.errands[k].x << ", " << t.errands[k].y << "]";
    }
    out << "]}\n";
  }
}

}  // namespace wfsim

#include "wfsim/scenario.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "wfsim/errors.hpp"
#include "wfsim/yaml_util.hpp"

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
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000 || static_cast<long>(w) * h > 100000000L) {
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

}  // namespace

Scenario loadScenarioYaml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = loadFile(file);
  if (!root.IsMap()) throw InputError(file, "the scenario is not a YAML mapping");
  Scenario s;
  const YAML::Node mapNode = require(file, root, "map", "the scenario");
  if (mapNode.IsScalar()) {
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
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "map" && key != "radius" && key != "speed" && key != "agents") {
      throw InputError(where(file, kv.first), "unknown key '" + key + "'");
    }
  }
  const YAML::Node agents = require(file, root, "agents", "the scenario");
  if (!agents.IsSequence()) throw InputError(where(file, agents), "'agents' must be a list");
  for (const YAML::Node& a : agents) {
    if (!a.IsMap()) throw InputError(where(file, a), "an agent must be a mapping");
    Agent agent;
    agent.name =
        a["name"] ? text(file, a["name"], "name") : "agent" + std::to_string(s.agents.size());
    agent.start = parseCell(file, require(file, a, "start", "agent '" + agent.name + "'"), "start");
    agent.goal = parseCell(file, require(file, a, "goal", "agent '" + agent.name + "'"), "goal");
    agent.radius = a["radius"] ? positive(file, a["radius"], "radius") : radius;
    agent.speed = a["speed"] ? positive(file, a["speed"], "speed") : speed;
    for (const auto& kv : a) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "start" && key != "goal" && key != "radius" && key != "speed") {
        throw InputError(where(file, kv.first), "unknown agent key '" + key + "'");
      }
    }
    s.agents.push_back(agent);
  }
  std::set<std::string> names;
  for (const Agent& a : s.agents) {
    if (!names.insert(a.name).second)
      throw InputError(file, "duplicate agent name '" + a.name + "'");
  }
  checkScenario(s, file);
  return s;
}

Scenario loadMovingAiScen(const std::filesystem::path& path, int agentLimit) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "cannot open the scenario file");
  std::string line;
  int lineNo = 1;
  if (!std::getline(in, line) || (line.rfind("version", 0) != 0)) {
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
      std::size_t used = 0;
      try {
        v[k] = std::stoi(cols[2 + k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cols[2 + k].size()) {
        throw InputError(
            here, "column " + std::to_string(3 + k) + " is not an integer: '" + cols[2 + k] + "'");
      }
    }
    if (s.agents.empty()) {
      s.mapFile = cols[1];
      s.map = loadMovingAiMap(path.parent_path() / s.mapFile);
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

Scenario loadScenario(const std::filesystem::path& path, int agentLimit) {
  const std::string ext = path.extension().string();
  if (ext == ".scen") return loadMovingAiScen(path, agentLimit);
  Scenario s = loadScenarioYaml(path);
  if (agentLimit > 0) {
    if (static_cast<int>(s.agents.size()) < agentLimit) {
      throw InputError(path.string(), "asked for " + std::to_string(agentLimit) +
                                          " agents, the file holds " +
                                          std::to_string(s.agents.size()));
    }
    s.agents.resize(agentLimit);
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
  auto tooClose = [&](const std::map<Cell, int>& points, const char* what) {
    for (const auto& [cell, i] : points) {
      const Agent& a = s.agents[i];
      const int reach = static_cast<int>(std::ceil(2.0 * a.radius + 1.0));
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          auto it = points.find({cell.x + dx, cell.y + dy});
          if (it == points.end() || it->second <= i) continue;
          const Agent& b = s.agents[it->second];
          if (std::hypot(dx, dy) < a.radius + b.radius - kContactTolerance) {
            throw InputError(where, std::string("agents '") + a.name + "' and '" + b.name +
                                        "' have " + what + "s closer than the sum of their radii");
          }
        }
      }
    }
  };
  tooClose(starts, "start");
  tooClose(goals, "goal");
}

void writeScenarioYaml(std::ostream& out, const Scenario& s) {
  if (!s.mapFile.empty()) {
    out << "map: " << s.mapFile << "\n";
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
  out.precision(17);
  out << "agents:\n";
  for (const Agent& a : s.agents) {
    out << "  - {name: " << a.name << ", start: [" << a.start.x << ", " << a.start.y << "], goal: ["
        << a.goal.x << ", " << a.goal.y << "]";
    if (a.radius != kDefaultRadius) out << ", radius: " << a.radius;
    if (a.speed != kDefaultSpeed) out << ", speed: " << a.speed;
    out << "}\n";
  }
}

}  // namespace wfsim

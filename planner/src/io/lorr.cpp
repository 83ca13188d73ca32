// LoRR problems: the problem JSON (read by yaml-cpp, JSON being YAML's flow style, which gives
// every node its line), the agents file and the tasks file.

#include "wfsim/lorr.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "io/input_file.hpp"
#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"

namespace wfsim {

namespace {

using namespace yamlutil;

// Agents and tasks files: at most this large (the 2024 task files are about 1 MB).
constexpr std::uintmax_t kMaxListBytes = std::uintmax_t{1} << 30;

// The lines of a LoRR list file: an optional "# version" line, the count, then one line per item
// of comma-separated locations. Blank lines are skipped; each item keeps its line number.
struct ListFile {
  std::string file;
  int countLine = 0;
  long long count = 0;
  std::vector<std::vector<long long>> items;
  std::vector<int> lines;
};

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

// The integers of `text`, separated by commas (spaces around them allowed).
bool parseIntegers(std::string_view text, std::vector<long long>& out) {
  out.clear();
  std::size_t i = 0;
  auto skipSpace = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  };
  while (true) {
    skipSpace();
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), v);
    if (ec != std::errc() || end == text.data() + i) return false;
    out.push_back(v);
    i = static_cast<std::size_t>(end - text.data());
    skipSpace();
    if (i == text.size()) return true;
    if (text[i] != ',') return false;
    ++i;
  }
}

ListFile parseListFile(const std::string& text, const std::string& file, const std::string& what) {
  ListFile list;
  list.file = file;
  std::vector<long long> values;
  int lineNo = 0, blankAt = 0;
  bool haveCount = false;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos) {
      // A blank line among the items is an empty one; blank lines after them are nothing.
      if (haveCount && blankAt == 0 && static_cast<long long>(list.items.size()) < list.count)
        blankAt = lineNo;
      continue;
    }
    if (blankAt > 0) {
      throw InputError(at(list.file, blankAt),
                       what == "tasks" ? "an empty errand list" : "an empty line, not a location");
    }
    if (line[first] == '#') {
      if (haveCount || lineNo != 1) {
        throw InputError(at(list.file, lineNo), "a comment line is allowed only as the first");
      }
      continue;
    }
    if (!parseIntegers(line, values)) {
      throw InputError(at(list.file, lineNo),
                       "expected comma-separated whole numbers, got " +
                           yamlutil::quoted(std::string(line.substr(0, 40))));
    }
    if (!haveCount) {
      if (values.size() != 1 || values[0] < 0 || values[0] > 100'000'000) {
        throw InputError(at(list.file, lineNo),
                         "expected the number of " + what + " (one whole number >= 0)");
      }
      haveCount = true;
      list.count = values[0];
      list.countLine = lineNo;
      continue;
    }
    if (static_cast<long long>(list.items.size()) == list.count) {
      throw InputError(at(list.file, lineNo), "more lines than the " + std::to_string(list.count) +
                                                  " " + what + " the file announces");
    }
    list.items.push_back(values);
    list.lines.push_back(lineNo);
  }
  if (!haveCount) throw InputError(list.file, "empty " + what + " file (no count line)");
  if (static_cast<long long>(list.items.size()) < list.count) {
    throw InputError(list.file, "announces " + std::to_string(list.count) + " " + what +
                                    " on line " + std::to_string(list.countLine) + " but holds " +
                                    std::to_string(list.items.size()));
  }
  return list;
}

ListFile readListFile(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path.string(), "cannot open the " + what + " file");
  }
  return parseListFile(readRegularFile(path, kMaxListBytes), path.string(), what);
}

// The cell of a LoRR location, checked against the map.
Cell cellOf(const GridMap& map, long long location, const std::string& where) {
  const long long cells = static_cast<long long>(map.width()) * map.height();
  if (location < 0 || location >= cells) {
    throw InputError(where, "location " + std::to_string(location) + " is outside the " +
                                std::to_string(map.height()) + "x" + std::to_string(map.width()) +
                                " map (row * width + col in 0.." + std::to_string(cells - 1) + ")");
  }
  const Cell c{static_cast<int>(location % map.width()), static_cast<int>(location / map.width())};
  if (map.blocked(c)) {
    throw InputError(where, "location " + std::to_string(location) + " (row " +
                                std::to_string(c.y) + ", col " + std::to_string(c.x) +
                                ") is on an obstacle");
  }
  return c;
}

std::string textOf(const std::string& file, const YAML::Node& root, const char* key) {
  return text(file, require(file, root, key, "the problem"), key);
}

LorrDelays parseDelays(const std::string& file, const YAML::Node& node) {
  if (!node.IsMap()) throw InputError(where(file, node), "'delayConfig' must be an object");
  LorrDelays d;
  auto need = [&](const char* key) { return require(file, node, key, "delayConfig"); };
  d.seed = integer(file, need("seed"), "seed");
  d.minDelay = integer(file, need("minDelay"), "minDelay");
  d.maxDelay = integer(file, need("maxDelay"), "maxDelay");
  if (d.minDelay < 0 || d.maxDelay < d.minDelay) {
    throw InputError(where(file, node["maxDelay"]), "needs 0 <= minDelay <= maxDelay");
  }
  d.eventModel = text(file, need("eventModel"), "eventModel");
  if (d.eventModel != "bernoulli" && d.eventModel != "poisson") {
    throw InputError(
        where(file, node["eventModel"]),
        "'eventModel' must be bernoulli or poisson, not " + yamlutil::quoted(d.eventModel));
  }
  d.pDelay = number(file, need("pDelay"), "pDelay");
  if (!(d.pDelay >= 0.0 && d.pDelay <= 1.0)) {
    throw InputError(where(file, node["pDelay"]), "'pDelay' must be in [0, 1]");
  }
  d.durationModel = text(file, need("durationModel"), "durationModel");
  if (d.durationModel != "uniform" && d.durationModel != "gaussian") {
    throw InputError(
        where(file, node["durationModel"]),
        "'durationModel' must be uniform or gaussian, not " + yamlutil::quoted(d.durationModel));
  }
  if (node["gaussMeanRatio"]) d.gaussMeanRatio = number(file, node["gaussMeanRatio"], "ratio");
  if (node["gaussStdRatio"]) d.gaussStdRatio = number(file, node["gaussStdRatio"], "ratio");
  return d;
}

}  // namespace

std::vector<Task> parseLorrTasks(const std::string& text, const std::string& file,
                                 const GridMap& map) {
  const ListFile tasks = parseListFile(text, file, "tasks");
  if (tasks.items.empty()) throw InputError(tasks.file, "holds no tasks");
  std::vector<Task> out;
  out.reserve(tasks.items.size());
  for (std::size_t k = 0; k < tasks.items.size(); ++k) {
    const std::string here = at(tasks.file, tasks.lines[k]);
    Task t;
    t.name = "task" + std::to_string(k);
    for (long long location : tasks.items[k]) t.errands.push_back(cellOf(map, location, here));
    out.push_back(std::move(t));
  }
  return out;
}

int LorrSettings::revealCount(int teamSize) const {
  if (edition == 2023) return teamSize;
  return std::max(1, static_cast<int>(numTasksReveal * teamSize));
}

Scenario loadLorrProblem(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path.string(), "cannot open the problem file");
  }
  return parseLorrProblem(readRegularFile(path, kMaxYamlBytes), path);
}

Scenario parseLorrProblem(const std::string& jsonText, const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = loadText(jsonText, file);
  } catch (const InputError& e) {
    // The reader is YAML's; the file is JSON.
    std::string message = e.what();
    if (const std::size_t at = message.find("YAML syntax error"); at != std::string::npos) {
      message.replace(at, 4, "JSON");
    }
    throw InputError("", message);
  }
  if (!root.IsMap()) throw InputError(file, "a LoRR problem must be a JSON object");
  static const std::set<std::string> known = {
      "mapFile", "agentFile",    "teamSize",  "taskFile",    "numTasksReveal",
      "version", "agentCounter", "agentSize", "delayConfig", "taskAssignmentStrategy"};
  for (const auto& kv : root) {
    const std::string key = keyText(file, kv.first);
    if (!known.count(key)) throw InputError(where(file, kv.first), "unknown key '" + key + "'");
  }
  LorrSettings lorr;
  if (root["version"]) lorr.version = text(file, root["version"], "version");
  lorr.edition = lorr.version.find("2026") != std::string::npos   ? 2026
                 : lorr.version.find("2024") != std::string::npos ? 2024
                 : lorr.version.empty()                           ? 2023
                                                                  : 2024;
  if (root["taskAssignmentStrategy"]) {
    lorr.taskAssignmentStrategy =
        text(file, root["taskAssignmentStrategy"], "taskAssignmentStrategy");
    const std::string& s = lorr.taskAssignmentStrategy;
    if (s != "greedy" && s != "roundrobin" && s != "roundrobin_fixed" && s != "roundrobin-fixed") {
      throw InputError(where(file, root["taskAssignmentStrategy"]),
                       "'taskAssignmentStrategy' must be greedy, roundrobin or roundrobin_fixed");
    }
    lorr.edition = 2023;
  }
  if (root["numTasksReveal"]) {
    lorr.numTasksReveal = number(file, root["numTasksReveal"], "numTasksReveal");
    if (!(lorr.numTasksReveal > 0.0) || lorr.numTasksReveal > 1e6) {
      throw InputError(where(file, root["numTasksReveal"]), "'numTasksReveal' must be positive");
    }
  }
  if (root["agentCounter"]) {
    lorr.agentCounter = integer(file, root["agentCounter"], "agentCounter");
    if (lorr.agentCounter <= 0)
      throw InputError(where(file, root["agentCounter"]), "'agentCounter' must be positive");
  }
  if (root["agentSize"]) {
    lorr.agentSize = number(file, root["agentSize"], "agentSize");
    if (!(lorr.agentSize > 0.0))
      throw InputError(where(file, root["agentSize"]), "'agentSize' must be positive");
  }
  if (root["delayConfig"]) lorr.delays = parseDelays(file, root["delayConfig"]);
  const YAML::Node teamNode = require(file, root, "teamSize", "the problem");
  const int teamSize = integer(file, teamNode, "teamSize");
  if (teamSize <= 0) throw InputError(where(file, teamNode), "'teamSize' must be positive");
  const std::filesystem::path dir = path.parent_path();

  Scenario s;
  s.lifelong = true;
  s.mapFile = textOf(file, root, "mapFile");
  s.map = loadMovingAiMap(dir / s.mapFile);
  lorr.agentFile = textOf(file, root, "agentFile");
  lorr.taskFile = textOf(file, root, "taskFile");

  const ListFile agents = readListFile(dir / lorr.agentFile, "agents");
  if (agents.count < teamSize) {
    throw InputError(where(file, teamNode), "'teamSize' is " + std::to_string(teamSize) + " but " +
                                                agents.file + " holds " +
                                                std::to_string(agents.count) + " agents");
  }
  std::map<Cell, int> taken;
  for (int i = 0; i < teamSize; ++i) {
    const std::string here = at(agents.file, agents.lines[i]);
    if (agents.items[i].size() != 1) throw InputError(here, "expected one location per agent");
    Agent a;
    a.name = "agent" + std::to_string(i);
    a.start = a.goal = cellOf(s.map, agents.items[i][0], here);
    if (auto [it, fresh] = taken.emplace(a.start, i); !fresh) {
      throw InputError(here, "agent " + std::to_string(i) + " starts where agent " +
                                 std::to_string(it->second) + " does");
    }
    s.agents.push_back(a);
    s.parking.push_back(a.start);
  }

  std::error_code ec;
  const std::filesystem::path taskPath = dir / lorr.taskFile;
  if (!std::filesystem::exists(taskPath, ec)) {
    throw InputError(taskPath.string(), "cannot open the tasks file");
  }
  s.tasks = parseLorrTasks(readRegularFile(taskPath, kMaxListBytes), taskPath.string(), s.map);
  s.lorr = std::move(lorr);
  checkScenario(s, file);
  return s;
}

}  // namespace wfsim

#include "wfsim/discrete_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "discrete/unit_time.hpp"
#include "io/input_file.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"

namespace wfsim {

namespace {

// A cursor over one line of text that names its place in messages as file:line:column.
class LineReader {
 public:
  LineReader(const std::string& line, const std::string& file, int lineNo)
      : line_(line), file_(file), lineNo_(lineNo) {}

  bool atEnd() const { return pos_ >= line_.size(); }
  void skipSpaces() {
    while (pos_ < line_.size() && (line_[pos_] == ' ' || line_[pos_] == '\t')) ++pos_;
  }
  bool accept(const std::string& token) {
    if (line_.compare(pos_, token.size(), token) != 0) return false;
    pos_ += token.size();
    return true;
  }
  void expect(const std::string& token) {
    if (!accept(token)) fail("expected '" + token + "'");
  }
  // A whole number of at most six digits (no sign): every index here is a cell or a step.
  int number() {
    const std::size_t start = pos_;
    while (pos_ < line_.size() && pos_ - start < 7 && line_[pos_] >= '0' && line_[pos_] <= '9') {
      ++pos_;
    }
    if (pos_ == start) fail("expected a whole number");
    if (pos_ - start > 6) {
      pos_ = start;
      fail("a number of more than six digits");
    }
    return std::stoi(line_.substr(start, pos_ - start));
  }
  std::size_t column() const { return pos_ + 1; }
  [[noreturn]] void fail(const std::string& problem, std::size_t column = 0) const {
    throw InputError(
        file_ + ":" + std::to_string(lineNo_) + ":" + std::to_string(column ? column : pos_ + 1),
        problem);
  }

 private:
  const std::string& line_;
  const std::string& file_;
  int lineNo_;
  std::size_t pos_ = 0;
};

// A cell checked against the map and against the agent's previous cell.
void checkStep(const LineReader& in, std::size_t column, const GridMap& map, Cell cell,
               const std::vector<Cell>& path) {
  if (!map.inBounds(cell)) {
    in.fail("cell " + toString(cell) + " is outside the " + std::to_string(map.width()) + "x" +
                std::to_string(map.height()) + " map",
            column);
  }
  if (map.blocked(cell)) in.fail("cell " + toString(cell) + " is blocked on the map", column);
  if (!path.empty()) {
    const Cell p = path.back();
    if (std::abs(p.x - cell.x) + std::abs(p.y - cell.y) > 1) {
      in.fail("step from " + toString(p) + " to " + toString(cell) +
                  " is not to a 4-neighbour or the same cell",
              column);
    }
  }
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

DiscretePlan parseAgentLines(const std::vector<std::string>& lines, const std::string& file,
                             const GridMap& map) {
  DiscretePlan plan;
  std::vector<bool> given;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    LineReader in(lines[k], file, static_cast<int>(k + 1));
    in.skipSpaces();
    if (in.atEnd()) continue;
    in.expect("Agent");
    in.skipSpaces();
    const std::size_t idColumn = in.column();
    const int id = in.number();
    in.skipSpaces();
    in.expect(":");
    if (id >= static_cast<int>(given.size())) {
      given.resize(id + 1, false);
      plan.paths.resize(id + 1);
    }
    if (given[id]) in.fail("agent " + std::to_string(id) + " is given twice", idColumn);
    given[id] = true;
    std::vector<Cell>& path = plan.paths[id];
    for (;;) {
      in.skipSpaces();
      if (in.atEnd()) break;
      const std::size_t column = in.column();
      in.expect("(");
      in.skipSpaces();
      const int row = in.number();
      in.skipSpaces();
      in.expect(",");
      in.skipSpaces();
      const int col = in.number();
      in.skipSpaces();
      in.expect(")");
      checkStep(in, column, map, {col, row}, path);
      path.push_back({col, row});
      in.skipSpaces();
      if (in.atEnd()) break;
      in.expect("->");
    }
    if (path.empty()) in.fail("agent " + std::to_string(id) + " has no cell");
  }
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (!given[i]) {
      throw InputError(file, "agent " + std::to_string(i) + " is missing (agents are 0.." +
                                 std::to_string(given.size() - 1) + ")");
    }
  }
  if (plan.paths.empty()) throw InputError(file, "no agent");
  return plan;
}

DiscretePlan parseLacamLog(const std::vector<std::string>& lines, std::size_t first,
                           const std::string& file, const GridMap& map) {
  DiscretePlan plan;
  int step = 0;
  for (std::size_t k = first; k < lines.size(); ++k) {
    LineReader in(lines[k], file, static_cast<int>(k + 1));
    in.skipSpaces();
    if (in.atEnd()) continue;
    const std::size_t stepColumn = in.column();
    if (in.number() != step) in.fail("expected step " + std::to_string(step), stepColumn);
    in.expect(":");
    std::size_t agents = 0;
    for (;;) {
      in.skipSpaces();
      if (in.atEnd()) break;
      const std::size_t column = in.column();
      in.expect("(");
      const int x = in.number();
      in.expect(",");
      const int y = in.number();
      in.expect(")");
      if (step == 0) plan.paths.emplace_back();
      if (agents == plan.paths.size()) in.fail("more agents than at step 0", column);
      checkStep(in, column, map, {x, y}, plan.paths[agents]);
      plan.paths[agents++].push_back({x, y});
      in.skipSpaces();
      if (in.atEnd()) break;
      in.expect(",");
    }
    if (agents != plan.paths.size()) in.fail("fewer agents than at step 0");
    if (agents == 0) in.fail("no agent");
    ++step;
  }
  if (plan.paths.empty()) throw InputError(file, "the solution has no step");
  return plan;
}

}  // namespace

DiscretePlan parseDiscretePlan(const std::string& text, const std::string& file,
                               const GridMap& map) {
  const std::vector<std::string> lines = linesOf(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    if (line.compare(start, 5, "Agent") == 0) return parseAgentLines(lines, file, map);
    if (line == "solution=") return parseLacamLog(lines, k + 1, file, map);
  }
  throw InputError(file,
                   "holds neither 'Agent i: (row,col)->...' lines nor a lacam3 log ('solution=')");
}

DiscretePlan readDiscretePlanFile(const std::filesystem::path& path, const GridMap& map) {
  return parseDiscretePlan(readRegularFile(path, 1ull << 30), path.string(), map);
}

void writeAgentLines(std::ostream& out, const DiscretePlan& plan) {
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    out << "Agent " << i << ": ";
    for (const Cell c : plan.paths[i]) out << "(" << c.y << "," << c.x << ")->";
    out << "\n";
  }
}

void writeLacamLog(std::ostream& out, const DiscretePlan& plan, const GridMap& map,
                   const std::string& mapName, const std::string& solver, double compTimeMs) {
  std::size_t steps = 0;
  for (const auto& path : plan.paths) steps = std::max(steps, path.size());
  // An agent's cost: the step from which it stays at its goal.
  long long soc = 0, socLb = 0, loss = 0;
  int makespan = 0, makespanLb = 0;
  GridDistance distance(map);
  for (const auto& path : plan.paths) {
    int arrival = static_cast<int>(path.size()) - 1;
    while (arrival > 0 && path[arrival - 1] == path.back()) --arrival;
    soc += arrival;
    makespan = std::max(makespan, arrival);
    for (int t = 1; t <= arrival; ++t) loss += !(path[t] == path.back() && path[t - 1] == path[t]);
    const int d = distance(path.front(), path.back());
    socLb += d;
    makespanLb = std::max(makespanLb, d);
  }
  out << "agents=" << plan.paths.size() << "\nmap_file=" << mapName << "\nsolver=" << solver
      << "\nsolved=1\nsoc=" << soc << "\nsoc_lb=" << socLb << "\nmakespan=" << makespan
      << "\nmakespan_lb=" << makespanLb << "\nsum_of_loss=" << loss << "\nsum_of_loss_lb=" << socLb
      << "\ncomp_time=" << compTimeMs << "\nseed=0\nstarts=";
  for (const auto& path : plan.paths) out << "(" << path.front().x << "," << path.front().y << "),";
  out << "\ngoals=";
  for (const auto& path : plan.paths) out << "(" << path.back().x << "," << path.back().y << "),";
  out << "\nsolution=\n";
  for (std::size_t t = 0; t < steps; ++t) {
    out << t << ":";
    for (const auto& path : plan.paths) {
      const Cell c = path[std::min(t, path.size() - 1)];
      out << "(" << c.x << "," << c.y << "),";
    }
    out << "\n";
  }
}

DiscretePlan discretePlanOf(const Plan& plan, const GridMap* map, const std::string& where) {
  DiscretePlan out;
  // Times and cells of a unit-time plan are whole numbers, up to the rounding of a written file.
  auto whole = [](double v, long long& n) {
    n = std::llround(v);
    return std::abs(v - static_cast<double>(n)) <= 1e-9 && std::abs(v) < 1e9;
  };
  for (const AgentPlan& a : plan.schedule) {
    std::vector<Cell>& path = out.paths.emplace_back();
    const auto& points = a.trajectory.points;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Waypoint& w = points[k];
      long long t = 0, x = 0, y = 0;
      auto fail = [&](const std::string& problem) {
        std::ostringstream msg;
        msg << "agent '" << a.name << "', waypoint " << k + 1 << " (t = " << w.t << "): " << problem
            << "; only unit-time plans (one cell a time unit, as ECBS, LaCAM and PIBT make) "
               "convert";
        throw InputError(where, msg.str());
      };
      if (!whole(w.t, t) || !whole(w.p.x(), x) || !whole(w.p.y(), y)) {
        fail("not a cell centre at a whole time");
      }
      const Cell cell{static_cast<int>(x), static_cast<int>(y)};
      if (map && !map->inBounds(cell)) fail("outside the map");
      if (k == 0) {
        if (t != 0) fail("the first waypoint is not at t = 0");
        path.push_back(cell);
        continue;
      }
      const Cell from = path.back();
      const long long steps = t - static_cast<long long>(path.size() - 1);
      const int dx = cell.x - from.x, dy = cell.y - from.y;
      const int cells = std::abs(dx) + std::abs(dy);
      if (steps <= 0) fail("not after the waypoint before it");
      if (cells != 0 && (dx != 0 && dy != 0)) fail("a move that is not along a row or column");
      if (cells != 0 && cells != steps) fail("a move that is not one cell a time unit");
      for (long long s = 1; s <= steps; ++s) {
        path.push_back(cells == 0 ? from
                                  : Cell{from.x + static_cast<int>(dx / cells * s),
                                         from.y + static_cast<int>(dy / cells * s)});
      }
    }
    if (path.empty()) throw InputError(where, "agent '" + a.name + "' has no waypoint");
  }
  return out;
}

Scenario scenarioOfDiscretePlan(const DiscretePlan& plan, const GridMap& map,
                                const std::string& mapFile) {
  Scenario s;
  s.mapFile = mapFile;
  s.map = map;
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    s.agents.push_back({"agent" + std::to_string(i), plan.paths[i].front(), plan.paths[i].back(),
                        kDefaultRadius, kDefaultSpeed});
  }
  return s;
}

Plan planOfDiscretePlan(const DiscretePlan& plan, const Scenario& scenario) {
  std::vector<std::vector<int>> cells(plan.paths.size());
  std::vector<const std::vector<int>*> paths;
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    for (const Cell c : plan.paths[i]) cells[i].push_back(scenario.map.index(c));
    paths.push_back(&cells[i]);
  }
  Plan out = discrete::unitTimePlan(scenario, paths);
  fillCommonStatistics(out, scenario, "imported", true, 0.0);
  return out;
}

}  // namespace wfsim

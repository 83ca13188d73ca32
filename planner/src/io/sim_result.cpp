#include "wfsim/sim_result.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>

#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/plan.hpp"

namespace wfsim::sim {

std::string modeName(Mode mode) {
  return mode == Mode::kDetect ? "detect" : "physical";
}

std::string executionName(Execution execution) {
  return execution == Execution::kTimed ? "timed" : "ordered";
}

std::string unfinishedName(Unfinished unfinished) {
  switch (unfinished) {
    case Unfinished::kStuck:
      return "stuck";
    case Unfinished::kStepLimit:
      return "step_limit";
    case Unfinished::kNo:
      break;
  }
  return "";
}

namespace {

// FNV-1a over the bytes of each value, little-endian whatever the machine.
class Fnv {
 public:
  void add(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) {
      h_ = (h_ ^ ((v >> (8 * k)) & 0xff)) * 0x100000001b3ULL;
    }
  }
  void add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    add(bits);
  }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (const char c : s) h_ = (h_ ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace

std::string resultDigest(const Scenario& s) {
  Fnv f;
  f.add(static_cast<std::uint64_t>(s.map.width()));
  f.add(static_cast<std::uint64_t>(s.map.height()));
  for (int y = 0; y < s.map.height(); ++y) {
    for (int x = 0; x < s.map.width(); ++x)
      f.add(static_cast<std::uint64_t>(s.map.blocked({x, y})));
  }
  for (const Agent& a : s.agents) {
    f.add(a.name);
    for (const int v : {a.start.x, a.start.y, a.goal.x, a.goal.y})
      f.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
    f.add(a.radius);
    f.add(a.speed);
  }
  return f.hex();
}

std::string resultDigest(const Plan& plan) {
  Fnv f;
  for (const AgentPlan& a : plan.schedule) {
    f.add(a.name);
    f.add(static_cast<std::uint64_t>(a.trajectory.points.size()));
    for (const Waypoint& w : a.trajectory.points) {
      f.add(w.t);
      f.add(w.p.x());
      f.add(w.p.y());
    }
  }
  return f.hex();
}

std::string resultMismatch(const SimResult& r, const Scenario& scenario, const Plan& plan) {
  if (!r.scenarioDigest.empty() && r.scenarioDigest != resultDigest(scenario))
    return "is a result of another scenario (its scenario_digest differs)";
  if (!r.planDigest.empty() && r.planDigest != resultDigest(plan))
    return "is a result of another plan (its plan_digest differs)";
  // An older file: what it says of each agent must match.
  for (std::size_t i = 0; i < r.agents.size() && i < plan.schedule.size(); ++i) {
    const double planned = plan.schedule[i].trajectory.arrivalTime();
    const double recorded = r.agents[i].plannedArrival;
    if (!(std::abs(planned - recorded) <= 1e-9 * std::max(1.0, std::abs(planned))))
      return "is a result of another plan: agent '" + plan.schedule[i].name +
             "' arrives at t = " + yamlutil::formatNumber(recorded) + " in its plan, at " +
             yamlutil::formatNumber(planned) + " in this";
  }
  for (std::size_t i = 0; i < r.executed.size() && i < scenario.agents.size(); ++i) {
    const Trajectory& tr = r.executed[i];
    if (!tr.points.empty() &&
        (tr.points.front().p - centerOf(scenario.agents[i].start)).norm() > 1e-6)
      return "is a result of another scenario: agent '" + scenario.agents[i].name +
             "' starts elsewhere in its executed motion";
  }
  return "";
}

namespace {

using yamlutil::formatNumber;

// ---- Writing: one function per section of the file, in the file's order.

// One entry of the mapping being written.
template <class T>
void put(YAML::Emitter& out, const char* key, const T& value) {
  out << YAML::Key << key << YAML::Value << value;
}

// A figure, in the shortest form that reads back exactly.
void putReal(YAML::Emitter& out, const char* key, double value) {
  put(out, key, formatNumber(value));
}

void emitPoint(YAML::Emitter& out, double x, double y) {
  out << YAML::Flow << YAML::BeginSeq << formatNumber(x) << formatNumber(y) << YAML::EndSeq;
}

void emitCell(YAML::Emitter& out, Cell cell) {
  out << YAML::Flow << YAML::BeginSeq << cell.x << cell.y << YAML::EndSeq;
}

std::string nameOf(const Scenario& scenario, int agent) {
  return scenario.agents.at(agent).name;
}

// A list of mappings under `key`, each written by each(item).
template <class T, class F>
void putRecords(YAML::Emitter& out, const char* key, const std::vector<T>& items, bool flow,
                F each) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const T& item : items) {
    if (flow) out << YAML::Flow;
    out << YAML::BeginMap;
    each(item);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

// A mapping under `key` from each agent's name to what each(item) writes, in flow style.
template <class T, class F>
void putByAgent(YAML::Emitter& out, const char* key, const std::vector<T>& items,
                const Scenario& scenario, F each) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out << YAML::Key << nameOf(scenario, static_cast<int>(i)) << YAML::Value << YAML::Flow;
    each(items[i]);
  }
  out << YAML::EndMap;
}

// Who a contact or a disagreement was between: robot `a` and robot `b`, or the wall cell.
void putParties(YAML::Emitter& out, const Scenario& scenario, int a, int b, Cell wallCell) {
  put(out, "a", nameOf(scenario, a));
  if (b >= 0) {
    put(out, "b", nameOf(scenario, b));
  } else {
    out << YAML::Key << "cell" << YAML::Value;
    emitCell(out, wallCell);
  }
}

// mode ... graph_build_time: the run's settings and summary figures.
void writeFigures(YAML::Emitter& out, const SimResult& r) {
  put(out, "mode", modeName(r.mode));
  putReal(out, "hz", r.hz);
  putReal(out, "tolerance", r.tolerance);
  put(out, "robot_contacts", r.robotContacts);
  put(out, "wall_contacts", r.wallContacts);
  putReal(out, "max_tracking_error", r.maxTrackingError);
  putReal(out, "simulated_time", r.simulatedTime);
  putReal(out, "wall_time", r.wallTime);
  putReal(out, "cpu_time", r.cpuTime);
  put(out, "steps", r.steps);
  putReal(out, "real_time_factor", r.realTimeFactor);
  put(out, "disagreements", r.disagreements);
  put(out, "execution", executionName(r.execution));
  if (r.maxAccel > 0.0) putReal(out, "max_accel", r.maxAccel);
  if (r.maxSpeed > 0.0) putReal(out, "max_speed", r.maxSpeed);
  put(out, "all_reached", r.allReached);
  if (r.unfinished != Unfinished::kNo) put(out, "unfinished", unfinishedName(r.unfinished));
  putReal(out, "planned_flowtime", r.plannedFlowtime);
  putReal(out, "executed_flowtime", r.executedFlowtime);
  putReal(out, "planned_makespan", r.plannedMakespan);
  putReal(out, "executed_makespan", r.executedMakespan);
  putReal(out, "held_time", r.heldTime);
  put(out, "dependencies", r.dependencies);
  putReal(out, "graph_build_time", r.graphBuildTime);
  // Quoted: 16 hex digits may read as a number elsewhere.
  for (const auto& [key, digest] :
       {std::pair{"scenario_digest", &r.scenarioDigest}, {"plan_digest", &r.planDigest}}) {
    if (!digest->empty()) out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << *digest;
  }
}

// stalls, delays, slowdown: the faults the run applied, each only when given.
void writeFaults(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  if (r.stalls) {
    out << YAML::Key << "stalls" << YAML::Value << YAML::Flow << YAML::BeginMap;
    putReal(out, "probability", r.stalls->probability);
    putReal(out, "min_duration", r.stalls->minDuration);
    putReal(out, "max_duration", r.stalls->maxDuration);
    put(out, "seed", r.stalls->seed);
    out << YAML::EndMap;
  }
  if (!r.delays.empty()) {
    putRecords(out, "delays", r.delays, true, [&](const Delay& d) {
      put(out, "agent", nameOf(scenario, d.agent));
      putReal(out, "at", d.at);
      putReal(out, "duration", d.duration);
    });
  }
  if (r.slowdown) {
    out << YAML::Key << "slowdown" << YAML::Value << YAML::Flow << YAML::BeginMap;
    putReal(out, "probability", r.slowdown->probability);
    putReal(out, "factor", r.slowdown->factor);
    put(out, "seed", r.slowdown->seed);
    out << YAML::EndMap;
  }
}

void writeContacts(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  putRecords(out, "contacts", r.contacts, false, [&](const ContactRecord& c) {
    put(out, "type", c.b >= 0 ? "robot" : "wall");
    putParties(out, scenario, c.a, c.b, c.wallCell);
    putReal(out, "start", c.start);
    putReal(out, "end", c.end);
    out << YAML::Key << "position" << YAML::Value;
    emitPoint(out, c.position.x(), c.position.y());
    putReal(out, "max_depth", c.maxDepth);
  });
}

void writeAgentOutcomes(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  if (r.agents.empty()) return;
  putByAgent(out, "agents", r.agents, scenario, [&](const AgentOutcome& a) {
    out << YAML::BeginMap;
    putReal(out, "planned_arrival", a.plannedArrival);
    putReal(out, "arrival", a.arrival);
    putReal(out, "held", a.held);
    put(out, "reached", a.reached);
    out << YAML::EndMap;
  });
}

void writeHolds(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  if (r.execution != Execution::kOrdered) return;
  putRecords(out, "holds", r.holds, true, [&](const HoldRecord& h) {
    put(out, "agent", nameOf(scenario, h.agent));
    put(out, "waits_for", nameOf(scenario, h.waitsFor));
    putReal(out, "start", h.start);
    putReal(out, "end", h.end);
  });
}

// The motion as executed, [t, x, y] per waypoint, so that render draws what happened.
void writeExecuted(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  if (r.executed.empty()) return;
  putByAgent(out, "executed", r.executed, scenario, [&](const Trajectory& tr) {
    out << YAML::BeginSeq;
    for (const Waypoint& w : tr.points) {
      out << YAML::Flow << YAML::BeginSeq << formatNumber(w.t) << formatNumber(w.p.x())
          << formatNumber(w.p.y()) << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  });
}

void writeDisagreements(YAML::Emitter& out, const SimResult& r, const Scenario& scenario) {
  putRecords(out, "disagreement_list", r.disagreementList, false, [&](const Disagreement& d) {
    putReal(out, "t", d.t);
    putParties(out, scenario, d.a, d.b, d.wallCell);
    put(out, "seen_by", d.sweptSaw ? "swept" : "box2d");
    putReal(out, "swept_depth", d.sweptDepth);
    putReal(out, "sampled_depth", d.sampledDepth);
  });
}

// ---- Reading: one function per section, in the reader's order (which decides the problem
// reported first when a file has several).

// Fields of one mapping of a result file, through the project's typed YAML access.
class Reader {
 public:
  Reader(const std::string& file, const Scenario& scenario) : file_(file), scenario_(scenario) {
    for (std::size_t i = 0; i < scenario.agents.size(); ++i)
      agents_.emplace(scenario.agents[i].name, static_cast<int>(i));
  }

  const std::string& file() const { return file_; }
  const Scenario& scenario() const { return scenario_; }
  std::string where(const YAML::Node& node) const { return yamlutil::where(file_, node); }
  YAML::Node require(const YAML::Node& map, const char* key) const {
    return yamlutil::require(file_, map, key, "the result");
  }
  std::string text(const YAML::Node& map, const char* key) const {
    return yamlutil::text(file_, require(map, key), key);
  }
  template <class T = int>
  T integer(const YAML::Node& map, const char* key) const {
    return yamlutil::integer<T>(file_, require(map, key), key);
  }
  // Infinite figures (a real-time factor over no wall time) are allowed.
  double real(const YAML::Node& map, const char* key) const {
    return yamlutil::number(file_, require(map, key), key, false);
  }
  std::pair<double, double> pair(const YAML::Node& map, const char* key) const {
    return yamlutil::numberPair(file_, require(map, key), key);
  }
  int agent(const YAML::Node& map, const char* key) const { return named(require(map, key)); }
  // The agent a scalar node names.
  int named(const YAML::Node& node) const {
    const std::string name = yamlutil::text(file_, node, "agent");
    auto it = agents_.find(name);
    if (it == agents_.end())
      throw InputError(where(node), "agent '" + name + "' is not in the scenario");
    return it->second;
  }

  // The items of the list under `key`, each read by read(reader, node); none when the key is
  // absent and not `required`.
  template <class T, class F>
  std::vector<T> records(const YAML::Node& root, const char* key, bool required, F read) const {
    std::vector<T> items;
    const YAML::Node list = required ? require(root, key) : root[key];
    if (!list) return items;
    if (!list.IsSequence())
      throw InputError(where(list), "'" + std::string(key) + "' must be a list");
    for (const YAML::Node& n : list) items.push_back(read(*this, n));
    return items;
  }

  // The mapping under `key` from agent names (undefined when absent).
  YAML::Node byAgent(const YAML::Node& root, const char* key) const {
    const YAML::Node map = root[key];
    if (map && !map.IsMap())
      throw InputError(where(map), "'" + std::string(key) + "' must be a mapping");
    return map;
  }

  // Who a contact or a disagreement was between: robot a and robot b (b when `robot`), or the
  // wall cell.
  void parties(const YAML::Node& n, bool robot, int& a, int& b, Cell& wallCell) const {
    a = agent(n, "a");
    if (robot) {
      b = agent(n, "b");
    } else {
      const auto [x, y] = pair(n, "cell");
      wallCell = {static_cast<int>(x), static_cast<int>(y)};
    }
  }

 private:
  std::string file_;
  const Scenario& scenario_;
  std::map<std::string, int> agents_;
};

// mode ... disagreements, execution: the run's settings and summary figures.
void readFigures(const Reader& in, const YAML::Node& root, SimResult& r) {
  const std::string mode = in.text(root, "mode");
  if (mode != "detect" && mode != "physical")
    throw InputError(in.where(root["mode"]), "mode must be detect or physical");
  r.mode = mode == "detect" ? Mode::kDetect : Mode::kPhysical;
  r.hz = in.real(root, "hz");
  r.tolerance = in.real(root, "tolerance");
  r.robotContacts = in.integer(root, "robot_contacts");
  r.wallContacts = in.integer(root, "wall_contacts");
  r.maxTrackingError = in.real(root, "max_tracking_error");
  r.simulatedTime = in.real(root, "simulated_time");
  r.wallTime = in.real(root, "wall_time");
  if (root["cpu_time"]) r.cpuTime = in.real(root, "cpu_time");
  r.steps = in.integer<long long>(root, "steps");
  r.realTimeFactor = in.real(root, "real_time_factor");
  r.disagreements = in.integer(root, "disagreements");
  if (const YAML::Node e = root["execution"]) {
    const std::string ex = in.text(root, "execution");
    if (ex != "timed" && ex != "ordered")
      throw InputError(in.where(e), "execution must be timed or ordered");
    r.execution = ex == "timed" ? Execution::kTimed : Execution::kOrdered;
  }
}

// The figures files of older versions may lack: they keep their defaults there.
void readLaterFigures(const Reader& in, const YAML::Node& root, SimResult& r) {
  auto optionalReal = [&](const char* key, double& into) {
    if (root[key]) into = in.real(root, key);
  };
  optionalReal("max_accel", r.maxAccel);
  optionalReal("max_speed", r.maxSpeed);
  optionalReal("planned_flowtime", r.plannedFlowtime);
  optionalReal("executed_flowtime", r.executedFlowtime);
  optionalReal("planned_makespan", r.plannedMakespan);
  optionalReal("executed_makespan", r.executedMakespan);
  optionalReal("held_time", r.heldTime);
  optionalReal("graph_build_time", r.graphBuildTime);
  if (root["dependencies"]) r.dependencies = in.integer<long long>(root, "dependencies");
  if (root["all_reached"]) r.allReached = in.integer<bool>(root, "all_reached");
  if (root["scenario_digest"]) r.scenarioDigest = in.text(root, "scenario_digest");
  if (root["plan_digest"]) r.planDigest = in.text(root, "plan_digest");
  if (const YAML::Node u = root["unfinished"]) {
    const std::string why = in.text(root, "unfinished");
    if (why == unfinishedName(Unfinished::kStuck)) {
      r.unfinished = Unfinished::kStuck;
    } else if (why == unfinishedName(Unfinished::kStepLimit)) {
      r.unfinished = Unfinished::kStepLimit;
    } else {
      throw InputError(in.where(u), "unfinished must be stuck or step_limit");
    }
  }
}

std::optional<Stalls> readStalls(const Reader& in, const YAML::Node& root) {
  const YAML::Node n = root["stalls"];
  if (!n) return std::nullopt;
  const Stalls st{in.real(n, "probability"), in.real(n, "min_duration"), in.real(n, "max_duration"),
                  in.integer<std::uint64_t>(n, "seed")};
  if (!(st.probability >= 0.0 && st.probability <= 1.0 && st.minDuration >= 0.0 &&
        st.maxDuration >= st.minDuration && std::isfinite(st.maxDuration))) {
    throw InputError(in.where(n), "the stalls need a probability in [0, 1], 0 <= DMIN <= DMAX");
  }
  return st;
}

std::optional<Slowdown> readSlowdown(const Reader& in, const YAML::Node& root) {
  const YAML::Node n = root["slowdown"];
  if (!n) return std::nullopt;
  const Slowdown sd{in.real(n, "probability"), in.real(n, "factor"),
                    in.integer<std::uint64_t>(n, "seed")};
  if (!(sd.probability >= 0.0 && sd.probability <= 1.0 && sd.factor >= 1.0 &&
        std::isfinite(sd.factor))) {
    throw InputError(in.where(n), "the slowdown needs a probability in [0, 1], a factor >= 1");
  }
  return sd;
}

std::vector<AgentOutcome> readAgentOutcomes(const Reader& in, const YAML::Node& root) {
  std::vector<AgentOutcome> agents;
  const YAML::Node map = in.byAgent(root, "agents");
  if (!map) return agents;
  agents.resize(in.scenario().agents.size());
  for (const auto& kv : map) {
    AgentOutcome& a = agents[in.named(kv.first)];
    a.plannedArrival = in.real(kv.second, "planned_arrival");
    a.arrival = in.real(kv.second, "arrival");
    a.held = in.real(kv.second, "held");
    a.reached = in.integer<bool>(kv.second, "reached");
  }
  return agents;
}

HoldRecord readHold(const Reader& in, const YAML::Node& n) {
  const HoldRecord h{in.agent(n, "agent"), in.agent(n, "waits_for"), in.real(n, "start"),
                     in.real(n, "end")};
  if (!(h.start <= h.end && std::isfinite(h.end)))
    throw InputError(in.where(n), "a hold's 'start' and 'end' must be finite, start <= end");
  return h;
}

// One agent's executed waypoints, appended to `tr`.
void readExecutedMotion(const Reader& in, const YAML::Node& list, Trajectory& tr) {
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(in.where(list), "the executed motion must be a list of [t, x, y]");
  for (const YAML::Node& w : list) {
    if (!w.IsSequence() || w.size() != 3)
      throw InputError(in.where(w), "an executed waypoint must be [t, x, y]");
    const double t = yamlutil::number(in.file(), w[0], "t"),
                 x = yamlutil::number(in.file(), w[1], "x"),
                 y = yamlutil::number(in.file(), w[2], "y");
    if (!tr.points.empty() && t < tr.points.back().t)
      throw InputError(in.where(w), "the executed motion goes back in time");
    tr.points.push_back({t, Vec2(x, y)});
  }
}

// Every agent's executed motion, or none.
std::vector<Trajectory> readExecuted(const Reader& in, const YAML::Node& root) {
  std::vector<Trajectory> executed;
  const YAML::Node map = in.byAgent(root, "executed");
  if (!map) return executed;
  const std::vector<Agent>& agents = in.scenario().agents;
  executed.resize(agents.size());
  std::vector<bool> seen(agents.size(), false);
  for (const auto& kv : map) {
    const int index = in.named(kv.first);
    readExecutedMotion(in, kv.second, executed[index]);
    seen[index] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i])
      throw InputError(in.where(map), "no executed motion for agent '" + agents[i].name + "'");
  }
  return executed;
}

Delay readDelay(const Reader& in, const YAML::Node& n) {
  const Delay d{in.agent(n, "agent"), in.real(n, "at"), in.real(n, "duration")};
  if (!(d.at >= 0.0 && d.duration >= 0.0 && std::isfinite(d.at + d.duration)))
    throw InputError(in.where(n), "a delay's 'at' and 'duration' must be finite and >= 0");
  return d;
}

ContactRecord readContact(const Reader& in, const YAML::Node& n) {
  ContactRecord c;
  const std::string type = in.text(n, "type");
  if (type != "robot" && type != "wall")
    throw InputError(in.where(n), "contact type must be robot or wall");
  in.parties(n, type == "robot", c.a, c.b, c.wallCell);
  c.start = in.real(n, "start");
  c.end = in.real(n, "end");
  const auto [px, py] = in.pair(n, "position");
  c.position = Vec2(px, py);
  c.maxDepth = in.real(n, "max_depth");
  return c;
}

Disagreement readDisagreement(const Reader& in, const YAML::Node& n) {
  Disagreement d;
  d.t = in.real(n, "t");
  in.parties(n, static_cast<bool>(n["b"]), d.a, d.b, d.wallCell);
  d.sweptSaw = in.text(n, "seen_by") == "swept";
  d.sweptDepth = in.real(n, "swept_depth");
  d.sampledDepth = in.real(n, "sampled_depth");
  return d;
}

}  // namespace

void writeSimResultFile(const std::filesystem::path& path, const SimResult& r,
                        const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  writeFigures(out, r);
  writeFaults(out, r, scenario);
  writeContacts(out, r, scenario);
  writeAgentOutcomes(out, r, scenario);
  writeHolds(out, r, scenario);
  writeExecuted(out, r, scenario);
  writeDisagreements(out, r, scenario);
  out << YAML::EndMap;
  if (!out.good()) throw ToolError("cannot format the result: " + out.GetLastError());
  writeOutputFile(path, std::string("# wfsim simulate result\n") + out.c_str() + "\n");
}

SimResult readSimResultFile(const std::filesystem::path& path, const Scenario& scenario) {
  const std::string file = path.string();
  const YAML::Node root = yamlutil::loadFile(file);
  const Reader in(file, scenario);
  if (!root.IsMap()) throw InputError(file, "the result is not a YAML mapping");
  SimResult r;
  readFigures(in, root, r);
  readLaterFigures(in, root, r);
  r.stalls = readStalls(in, root);
  r.agents = readAgentOutcomes(in, root);
  r.holds = in.records<HoldRecord>(root, "holds", false, readHold);
  r.executed = readExecuted(in, root);
  r.delays = in.records<Delay>(root, "delays", false, readDelay);
  r.slowdown = readSlowdown(in, root);
  r.contacts = in.records<ContactRecord>(root, "contacts", true, readContact);
  r.disagreementList = in.records<Disagreement>(root, "disagreement_list", false, readDisagreement);
  return r;
}

}  // namespace wfsim::sim

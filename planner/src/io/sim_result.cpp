#include "wfsim/sim_result.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "io/yaml_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"

namespace wfsim::sim {

std::string modeName(Mode mode) {
  return mode == Mode::kDetect ? "detect" : "physical";
}

std::string executionName(Execution execution) {
  return execution == Execution::kTimed ? "timed" : "ordered";
}

namespace {

using yamlutil::formatNumber;

void emitPoint(YAML::Emitter& out, double x, double y) {
  out << YAML::Flow << YAML::BeginSeq << formatNumber(x) << formatNumber(y) << YAML::EndSeq;
}

// Fields of one mapping of a result file, through the project's typed YAML access.
class Reader {
 public:
  Reader(const std::string& file, const Scenario& scenario) : file_(file) {
    for (std::size_t i = 0; i < scenario.agents.size(); ++i)
      agents_.emplace(scenario.agents[i].name, static_cast<int>(i));
  }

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

 private:
  std::string file_;
  std::map<std::string, int> agents_;
};

}  // namespace

void writeSimResultFile(const std::filesystem::path& path, const SimResult& r,
                        const Scenario& scenario) {
  auto name = [&](int i) { return scenario.agents.at(i).name; };
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << modeName(r.mode);
  out << YAML::Key << "hz" << YAML::Value << formatNumber(r.hz);
  out << YAML::Key << "tolerance" << YAML::Value << formatNumber(r.tolerance);
  out << YAML::Key << "robot_contacts" << YAML::Value << r.robotContacts;
  out << YAML::Key << "wall_contacts" << YAML::Value << r.wallContacts;
  out << YAML::Key << "max_tracking_error" << YAML::Value << formatNumber(r.maxTrackingError);
  out << YAML::Key << "simulated_time" << YAML::Value << formatNumber(r.simulatedTime);
  out << YAML::Key << "wall_time" << YAML::Value << formatNumber(r.wallTime);
  out << YAML::Key << "cpu_time" << YAML::Value << formatNumber(r.cpuTime);
  out << YAML::Key << "steps" << YAML::Value << r.steps;
  out << YAML::Key << "real_time_factor" << YAML::Value << formatNumber(r.realTimeFactor);
  out << YAML::Key << "disagreements" << YAML::Value << r.disagreements;
  out << YAML::Key << "execution" << YAML::Value << executionName(r.execution);
  if (r.maxAccel > 0.0) out << YAML::Key << "max_accel" << YAML::Value << formatNumber(r.maxAccel);
  if (r.maxSpeed > 0.0) out << YAML::Key << "max_speed" << YAML::Value << formatNumber(r.maxSpeed);
  out << YAML::Key << "all_reached" << YAML::Value << r.allReached;
  out << YAML::Key << "planned_flowtime" << YAML::Value << formatNumber(r.plannedFlowtime);
  out << YAML::Key << "executed_flowtime" << YAML::Value << formatNumber(r.executedFlowtime);
  out << YAML::Key << "planned_makespan" << YAML::Value << formatNumber(r.plannedMakespan);
  out << YAML::Key << "executed_makespan" << YAML::Value << formatNumber(r.executedMakespan);
  out << YAML::Key << "held_time" << YAML::Value << formatNumber(r.heldTime);
  out << YAML::Key << "dependencies" << YAML::Value << r.dependencies;
  out << YAML::Key << "graph_build_time" << YAML::Value << formatNumber(r.graphBuildTime);
  if (r.stalls) {
    out << YAML::Key << "stalls" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "probability" << YAML::Value << formatNumber(r.stalls->probability);
    out << YAML::Key << "min_duration" << YAML::Value << formatNumber(r.stalls->minDuration);
    out << YAML::Key << "max_duration" << YAML::Value << formatNumber(r.stalls->maxDuration);
    out << YAML::Key << "seed" << YAML::Value << r.stalls->seed;
    out << YAML::EndMap;
  }
  if (!r.delays.empty()) {
    out << YAML::Key << "delays" << YAML::Value << YAML::BeginSeq;
    for (const Delay& d : r.delays) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "agent" << YAML::Value << name(d.agent);
      out << YAML::Key << "at" << YAML::Value << formatNumber(d.at);
      out << YAML::Key << "duration" << YAML::Value << formatNumber(d.duration);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (r.slowdown) {
    out << YAML::Key << "slowdown" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "probability" << YAML::Value << formatNumber(r.slowdown->probability);
    out << YAML::Key << "factor" << YAML::Value << formatNumber(r.slowdown->factor);
    out << YAML::Key << "seed" << YAML::Value << r.slowdown->seed;
    out << YAML::EndMap;
  }
  out << YAML::Key << "contacts" << YAML::Value << YAML::BeginSeq;
  for (const ContactRecord& c : r.contacts) {
    out << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << (c.b >= 0 ? "robot" : "wall");
    out << YAML::Key << "a" << YAML::Value << name(c.a);
    if (c.b >= 0) {
      out << YAML::Key << "b" << YAML::Value << name(c.b);
    } else {
      out << YAML::Key << "cell" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.wallCell.x
          << c.wallCell.y << YAML::EndSeq;
    }
    out << YAML::Key << "start" << YAML::Value << formatNumber(c.start);
    out << YAML::Key << "end" << YAML::Value << formatNumber(c.end);
    out << YAML::Key << "position" << YAML::Value;
    emitPoint(out, c.position.x(), c.position.y());
    out << YAML::Key << "max_depth" << YAML::Value << formatNumber(c.maxDepth);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!r.agents.empty()) {
    out << YAML::Key << "agents" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < r.agents.size(); ++i) {
      const AgentOutcome& a = r.agents[i];
      out << YAML::Key << name(static_cast<int>(i)) << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "planned_arrival" << YAML::Value << formatNumber(a.plannedArrival);
      out << YAML::Key << "arrival" << YAML::Value << formatNumber(a.arrival);
      out << YAML::Key << "held" << YAML::Value << formatNumber(a.held);
      out << YAML::Key << "reached" << YAML::Value << a.reached;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (r.execution == Execution::kOrdered) {
    out << YAML::Key << "holds" << YAML::Value << YAML::BeginSeq;
    for (const HoldRecord& h : r.holds) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "agent" << YAML::Value << name(h.agent);
      out << YAML::Key << "waits_for" << YAML::Value << name(h.waitsFor);
      out << YAML::Key << "start" << YAML::Value << formatNumber(h.start);
      out << YAML::Key << "end" << YAML::Value << formatNumber(h.end);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!r.executed.empty()) {
    // The motion as executed, [t, x, y] per waypoint, so that render draws what happened.
    out << YAML::Key << "executed" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < r.executed.size(); ++i) {
      out << YAML::Key << name(static_cast<int>(i)) << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const Waypoint& w : r.executed[i].points) {
        out << YAML::Flow << YAML::BeginSeq << formatNumber(w.t) << formatNumber(w.p.x())
            << formatNumber(w.p.y()) << YAML::EndSeq;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "disagreement_list" << YAML::Value << YAML::BeginSeq;
  for (const Disagreement& d : r.disagreementList) {
    out << YAML::BeginMap;
    out << YAML::Key << "t" << YAML::Value << formatNumber(d.t);
    out << YAML::Key << "a" << YAML::Value << name(d.a);
    if (d.b >= 0) {
      out << YAML::Key << "b" << YAML::Value << name(d.b);
    } else {
      out << YAML::Key << "cell" << YAML::Value << YAML::Flow << YAML::BeginSeq << d.wallCell.x
          << d.wallCell.y << YAML::EndSeq;
    }
    out << YAML::Key << "seen_by" << YAML::Value << (d.sweptSaw ? "swept" : "box2d");
    out << YAML::Key << "swept_depth" << YAML::Value << formatNumber(d.sweptDepth);
    out << YAML::Key << "sampled_depth" << YAML::Value << formatNumber(d.sampledDepth);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good()) throw ToolError("cannot format the result: " + out.GetLastError());
  writeFileAtomically(path, std::string("# wfsim simulate result\n") + out.c_str() + "\n");
}

SimResult readSimResultFile(const std::filesystem::path& path, const Scenario& scenario) {
  const std::string file = path.string();
  const YAML::Node root = yamlutil::loadFile(file);
  const Reader in(file, scenario);
  if (!root.IsMap()) throw InputError(file, "the result is not a YAML mapping");
  SimResult r;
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
  if (const YAML::Node n = root["stalls"]) {
    const Stalls st{in.real(n, "probability"), in.real(n, "min_duration"),
                    in.real(n, "max_duration"), in.integer<std::uint64_t>(n, "seed")};
    if (!(st.probability >= 0.0 && st.probability <= 1.0 && st.minDuration >= 0.0 &&
          st.maxDuration >= st.minDuration && std::isfinite(st.maxDuration))) {
      throw InputError(in.where(n), "the stalls need a probability in [0, 1], 0 <= DMIN <= DMAX");
    }
    r.stalls = st;
  }
  if (const YAML::Node map = root["agents"]) {
    if (!map.IsMap()) throw InputError(in.where(map), "'agents' must be a mapping");
    r.agents.resize(scenario.agents.size());
    for (const auto& kv : map) {
      const int index = in.named(kv.first);
      AgentOutcome& a = r.agents[index];
      a.plannedArrival = in.real(kv.second, "planned_arrival");
      a.arrival = in.real(kv.second, "arrival");
      a.held = in.real(kv.second, "held");
      a.reached = in.integer<bool>(kv.second, "reached");
    }
  }
  if (const YAML::Node list = root["holds"]) {
    if (!list.IsSequence()) throw InputError(in.where(list), "'holds' must be a list");
    for (const YAML::Node& n : list) {
      const HoldRecord h{in.agent(n, "agent"), in.agent(n, "waits_for"), in.real(n, "start"),
                         in.real(n, "end")};
      if (!(h.start <= h.end && std::isfinite(h.end)))
        throw InputError(in.where(n), "a hold's 'start' and 'end' must be finite, start <= end");
      r.holds.push_back(h);
    }
  }
  if (const YAML::Node map = root["executed"]) {
    if (!map.IsMap()) throw InputError(in.where(map), "'executed' must be a mapping");
    r.executed.resize(scenario.agents.size());
    std::vector<bool> seen(scenario.agents.size(), false);
    for (const auto& kv : map) {
      const int index = in.named(kv.first);
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        throw InputError(in.where(kv.second), "the executed motion must be a list of [t, x, y]");
      Trajectory& tr = r.executed[index];
      for (const YAML::Node& w : kv.second) {
        if (!w.IsSequence() || w.size() != 3)
          throw InputError(in.where(w), "an executed waypoint must be [t, x, y]");
        const double t = yamlutil::number(file, w[0], "t"), x = yamlutil::number(file, w[1], "x"),
                     y = yamlutil::number(file, w[2], "y");
        if (!tr.points.empty() && t < tr.points.back().t)
          throw InputError(in.where(w), "the executed motion goes back in time");
        tr.points.push_back({t, Vec2(x, y)});
      }
      seen[index] = true;
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (!seen[i])
        throw InputError(in.where(map),
                         "no executed motion for agent '" + scenario.agents[i].name + "'");
    }
  }
  if (const YAML::Node list = root["delays"]) {
    if (!list.IsSequence()) throw InputError(in.where(list), "'delays' must be a list");
    for (const YAML::Node& n : list) {
      const Delay d{in.agent(n, "agent"), in.real(n, "at"), in.real(n, "duration")};
      if (!(d.at >= 0.0 && d.duration >= 0.0 && std::isfinite(d.at + d.duration))) {
        throw InputError(in.where(n), "a delay's 'at' and 'duration' must be finite and >= 0");
      }
      r.delays.push_back(d);
    }
  }
  if (const YAML::Node n = root["slowdown"]) {
    const Slowdown sd{in.real(n, "probability"), in.real(n, "factor"),
                      in.integer<std::uint64_t>(n, "seed")};
    if (!(sd.probability >= 0.0 && sd.probability <= 1.0 && sd.factor >= 1.0 &&
          std::isfinite(sd.factor))) {
      throw InputError(in.where(n), "the slowdown needs a probability in [0, 1], a factor >= 1");
    }
    r.slowdown = sd;
  }
  const YAML::Node contacts = in.require(root, "contacts");
  if (!contacts.IsSequence()) throw InputError(in.where(contacts), "'contacts' must be a list");
  for (const YAML::Node& n : contacts) {
    ContactRecord c;
    const std::string type = in.text(n, "type");
    if (type != "robot" && type != "wall")
      throw InputError(in.where(n), "contact type must be robot or wall");
    c.a = in.agent(n, "a");
    if (type == "robot") {
      c.b = in.agent(n, "b");
    } else {
      const auto [x, y] = in.pair(n, "cell");
      c.wallCell = {static_cast<int>(x), static_cast<int>(y)};
    }
    c.start = in.real(n, "start");
    c.end = in.real(n, "end");
    const auto [px, py] = in.pair(n, "position");
    c.position = Vec2(px, py);
    c.maxDepth = in.real(n, "max_depth");
    r.contacts.push_back(c);
  }
  if (const YAML::Node list = root["disagreement_list"]) {
    if (!list.IsSequence()) throw InputError(in.where(list), "'disagreement_list' must be a list");
    for (const YAML::Node& n : list) {
      Disagreement d;
      d.t = in.real(n, "t");
      d.a = in.agent(n, "a");
      if (n["b"]) {
        d.b = in.agent(n, "b");
      } else {
        const auto [x, y] = in.pair(n, "cell");
        d.wallCell = {static_cast<int>(x), static_cast<int>(y)};
      }
      d.sweptSaw = in.text(n, "seen_by") == "swept";
      d.sweptDepth = in.real(n, "swept_depth");
      d.sampledDepth = in.real(n, "sampled_depth");
      r.disagreementList.push_back(d);
    }
  }
  return r;
}

}  // namespace wfsim::sim

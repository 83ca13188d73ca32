#include <cmath>
#include <map>
#include <sstream>

#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/yaml_util.hpp"

namespace wfsim::sim {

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
  int agent(const YAML::Node& map, const char* key) const {
    const std::string name = text(map, key);
    auto it = agents_.find(name);
    if (it == agents_.end())
      throw InputError(where(map[key]), "agent '" + name + "' is not in the scenario");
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
  if (!out.good()) throw PlanningError("cannot format the result: " + out.GetLastError());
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

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {

namespace {

// Shortest text that reads back as the same double.
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : "0";
}

void emitPoint(YAML::Emitter& out, double x, double y) {
  out << YAML::Flow << YAML::BeginSeq << number(x) << number(y) << YAML::EndSeq;
}

class Reader {
 public:
  Reader(const std::string& file, const Scenario& scenario) : file_(file) {
    for (std::size_t i = 0; i < scenario.agents.size(); ++i)
      agents_.emplace(scenario.agents[i].name, static_cast<int>(i));
  }

  std::string where(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    return m.line < 0 ? file_ : file_ + ":" + std::to_string(m.line + 1);
  }
  YAML::Node require(const YAML::Node& map, const char* key) const {
    if (!map.IsMap()) throw InputError(where(map), "expected a mapping");
    YAML::Node n = map[key];
    if (!n) throw InputError(where(map), std::string("missing key '") + key + "'");
    return n;
  }
  template <class T>
  T scalar(const YAML::Node& map, const char* key) const {
    const YAML::Node n = require(map, key);
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
      return n.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(where(n), std::string("bad value for '") + key + "'");
    }
  }
  double real(const YAML::Node& map, const char* key) const {
    const double v = scalar<double>(map, key);
    if (std::isnan(v)) throw InputError(where(map[key]), std::string("'") + key + "' is NaN");
    return v;
  }
  std::pair<double, double> pair(const YAML::Node& map, const char* key) const {
    const YAML::Node n = require(map, key);
    if (!n.IsSequence() || n.size() != 2)
      throw InputError(where(n), std::string("'") + key + "' must be a list of two numbers");
    try {
      return {n[0].as<double>(), n[1].as<double>()};
    } catch (const YAML::Exception&) {
      throw InputError(where(n), std::string("'") + key + "' must be a list of two numbers");
    }
  }
  int agent(const YAML::Node& map, const char* key) const {
    const std::string name = scalar<std::string>(map, key);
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
  out << YAML::Key << "hz" << YAML::Value << number(r.hz);
  out << YAML::Key << "tolerance" << YAML::Value << number(r.tolerance);
  out << YAML::Key << "robot_contacts" << YAML::Value << r.robotContacts;
  out << YAML::Key << "wall_contacts" << YAML::Value << r.wallContacts;
  out << YAML::Key << "max_tracking_error" << YAML::Value << number(r.maxTrackingError);
  out << YAML::Key << "simulated_time" << YAML::Value << number(r.simulatedTime);
  out << YAML::Key << "wall_time" << YAML::Value << number(r.wallTime);
  out << YAML::Key << "cpu_time" << YAML::Value << number(r.cpuTime);
  out << YAML::Key << "steps" << YAML::Value << r.steps;
  out << YAML::Key << "real_time_factor" << YAML::Value << number(r.realTimeFactor);
  out << YAML::Key << "disagreements" << YAML::Value << r.disagreements;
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
    out << YAML::Key << "start" << YAML::Value << number(c.start);
    out << YAML::Key << "end" << YAML::Value << number(c.end);
    out << YAML::Key << "position" << YAML::Value;
    emitPoint(out, c.position.x(), c.position.y());
    out << YAML::Key << "max_depth" << YAML::Value << number(c.maxDepth);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "disagreement_list" << YAML::Value << YAML::BeginSeq;
  for (const Disagreement& d : r.disagreementList) {
    out << YAML::BeginMap;
    out << YAML::Key << "t" << YAML::Value << number(d.t);
    out << YAML::Key << "a" << YAML::Value << name(d.a);
    if (d.b >= 0) {
      out << YAML::Key << "b" << YAML::Value << name(d.b);
    } else {
      out << YAML::Key << "cell" << YAML::Value << YAML::Flow << YAML::BeginSeq << d.wallCell.x
          << d.wallCell.y << YAML::EndSeq;
    }
    out << YAML::Key << "seen_by" << YAML::Value << (d.sweptSaw ? "swept" : "box2d");
    out << YAML::Key << "swept_depth" << YAML::Value << number(d.sweptDepth);
    out << YAML::Key << "sampled_depth" << YAML::Value << number(d.sampledDepth);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good()) throw PlanningError("cannot format the result: " + out.GetLastError());
  writeFileAtomically(path, std::string("# wfsim simulate result\n") + out.c_str() + "\n");
}

SimResult readSimResultFile(const std::filesystem::path& path, const Scenario& scenario) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, "cannot open the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  const Reader in(file, scenario);
  if (!root.IsMap()) throw InputError(file, "the result is not a YAML mapping");
  SimResult r;
  const std::string mode = in.scalar<std::string>(root, "mode");
  if (mode != "detect" && mode != "physical")
    throw InputError(in.where(root["mode"]), "mode must be detect or physical");
  r.mode = mode == "detect" ? Mode::kDetect : Mode::kPhysical;
  r.hz = in.real(root, "hz");
  r.tolerance = in.real(root, "tolerance");
  r.robotContacts = in.scalar<int>(root, "robot_contacts");
  r.wallContacts = in.scalar<int>(root, "wall_contacts");
  r.maxTrackingError = in.real(root, "max_tracking_error");
  r.simulatedTime = in.real(root, "simulated_time");
  r.wallTime = in.real(root, "wall_time");
  if (root["cpu_time"]) r.cpuTime = in.real(root, "cpu_time");
  r.steps = in.scalar<long long>(root, "steps");
  r.realTimeFactor = in.real(root, "real_time_factor");
  r.disagreements = in.scalar<int>(root, "disagreements");
  const YAML::Node contacts = in.require(root, "contacts");
  if (!contacts.IsSequence()) throw InputError(in.where(contacts), "'contacts' must be a list");
  for (const YAML::Node& n : contacts) {
    ContactRecord c;
    const std::string type = in.scalar<std::string>(n, "type");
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
      d.sweptSaw = in.scalar<std::string>(n, "seen_by") == "swept";
      d.sweptDepth = in.real(n, "swept_depth");
      d.sampledDepth = in.real(n, "sampled_depth");
      r.disagreementList.push_back(d);
    }
  }
  return r;
}

}  // namespace wfsim::sim

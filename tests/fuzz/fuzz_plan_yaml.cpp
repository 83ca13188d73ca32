// Plan YAML reader: an accepted plan is written and read back with the same names, waypoints and
// statistics; and the schedule's line reader agrees with yaml-cpp alone on every input, the
// input itself and what the writer makes of it (the same plan, or the same message).
#include <cmath>
#include <sstream>

#include "fuzz_util.hpp"
#include "io/schedule_lines.hpp"
#include "wfsim/plan.hpp"

namespace {

using wfsim::Statistics;
using wfsim::StatValue;

// Numbers compare by value: a double that is a whole number is written as one and reads back as
// an integer.
bool sameValue(const StatValue& a, const StatValue& b) {
  auto num = [](const StatValue& v, double& out) {
    if (const double* d = std::get_if<double>(&v)) return out = *d, true;
    if (const long long* i = std::get_if<long long>(&v)) return out = static_cast<double>(*i), true;
    return false;
  };
  double x = 0, y = 0;
  if (num(a, x) && num(b, y)) return x == y || (std::isnan(x) && std::isnan(y));
  return a == b;
}

bool sameStats(const Statistics& a, const Statistics& b) {
  if (a.items().size() != b.items().size()) return false;
  for (std::size_t i = 0; i < a.items().size(); ++i) {
    if (a.items()[i].first != b.items()[i].first) return false;
    if (!sameValue(a.items()[i].second, b.items()[i].second)) return false;
  }
  return true;
}

// The plan read with the schedule's line reader, or by yaml-cpp alone.
wfsim::Plan readPlan(const std::string& text, bool treeOnly) {
  return treeOnly ? wfsim::parsePlanYamlTree(text, "fuzz-plan.yaml")
                  : wfsim::parsePlanYaml(text, "fuzz-plan.yaml");
}

// The plan as written, numbers exact, with its source.
std::string shownPlan(const wfsim::Plan& p) {
  std::ostringstream out;
  out << p.source.scenario << "\n" << p.source.agents << "\n";
  wfsim::writePlanYaml(out, p);
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wfsim;
  fuzz::lineReaderAgrees(fuzz::text(data, size), readPlan, shownPlan);
  fuzz::acceptOrRefuse([&] {
    const Plan plan = parsePlanYaml(fuzz::text(data, size), "fuzz-plan.yaml");
    std::ostringstream out;
    writePlanYaml(out, plan);
    fuzz::lineReaderAgrees(out.str(), readPlan, shownPlan);
    Plan back;
    try {
      back = parsePlanYaml(out.str(), "written-plan.yaml");
    } catch (const InputError& e) {
      fuzz::roundTripBroken(std::string("the written plan is refused: ") + e.what(), out.str());
    }
    if (!sameStats(plan.stats, back.stats)) fuzz::roundTripBroken("the statistics", out.str());
    if (back.schedule.size() != plan.schedule.size())
      fuzz::roundTripBroken("the schedule", out.str());
    for (std::size_t i = 0; i < plan.schedule.size(); ++i) {
      const AgentPlan& a = plan.schedule[i];
      const AgentPlan& b = back.schedule[i];
      if (a.name != b.name || !sameStats(a.stats, b.stats) ||
          a.trajectory.points.size() != b.trajectory.points.size()) {
        fuzz::roundTripBroken("agent '" + a.name + "'", out.str());
      }
      for (std::size_t k = 0; k < a.trajectory.points.size(); ++k) {
        if (a.trajectory.points[k].t != b.trajectory.points[k].t ||
            a.trajectory.points[k].p != b.trajectory.points[k].p) {
          fuzz::roundTripBroken("a waypoint of '" + a.name + "'", out.str());
        }
      }
    }
  });
  return 0;
}

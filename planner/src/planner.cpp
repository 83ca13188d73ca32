#include "wfsim/planner.hpp"

#include <algorithm>
#include <numeric>

#include "planners.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/yaml_util.hpp"

namespace wfsim {

namespace {

struct Registration {
  const char* name;
  std::unique_ptr<Planner> (*make)();
};

constexpr Registration kPlanners[] = {
    {"c-repair", [] { return makeRepairPlanner(false); }},
    {"aa-repair", [] { return makeRepairPlanner(true); }},
    {"c-sipp", [] { return makeSippPlanner(false); }},
    {"aa-sipp", [] { return makeSippPlanner(true); }},
    {"ecbs", [] { return makeEcbsPlanner(); }},
    {"naive", [] { return makeNaivePlanner(); }},
};

}  // namespace

std::unique_ptr<Planner> makePlanner(const std::string& algorithm) {
  for (const Registration& r : kPlanners) {
    if (algorithm == r.name) return r.make();
  }
  std::string known;
  for (const Registration& r : kPlanners) known += std::string(known.empty() ? "" : ", ") + r.name;
  throw InputError("--algo", "unknown algorithm '" + algorithm + "' (one of " + known + ")");
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const Registration& r : kPlanners) names.emplace_back(r.name);
  return names;
}

std::vector<int> priorityOrder(const Scenario& scenario, const PlannerOptions& options) {
  std::vector<int> order(scenario.agents.size());
  std::iota(order.begin(), order.end(), 0);
  if (options.order == "fifo") return order;
  if (options.order == "random") {
    Rng rng(options.seed);
    rng.shuffle(order);
    return order;
  }
  if (options.order != "shortest-first" && options.order != "longest-first") {
    throw InputError("--order", "unknown order '" + options.order +
                                    "' (one of fifo, shortest-first, longest-first, random)");
  }
  std::vector<double> length(order.size());
  GridDistance distance(scenario.map);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Agent& a = scenario.agents[i];
    length[i] = distance(a.goal, a.start) / a.speed;
  }
  const bool shortest = options.order == "shortest-first";
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return shortest ? length[x] < length[y] : length[x] > length[y];
  });
  return order;
}

Deadline::Deadline(double seconds) : start_(std::chrono::steady_clock::now()), seconds_(seconds) {}

double Deadline::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Deadline::passed() const {
  return elapsed() > seconds_;
}

std::vector<std::uint8_t> endpointMask(const Scenario& scenario, int self) {
  std::vector<std::uint8_t> mask(scenario.map.cellCount(), 0);
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    if (static_cast<int>(i) == self) continue;
    mask[scenario.map.index(scenario.agents[i].start)] = 1;
    mask[scenario.map.index(scenario.agents[i].goal)] = 1;
  }
  if (self >= 0) {
    mask[scenario.map.index(scenario.agents[self].start)] = 0;
    mask[scenario.map.index(scenario.agents[self].goal)] = 0;
  }
  return mask;
}

Plan failedPlan(const Scenario& scenario, const std::string& algorithm, double runtime,
                const std::string& message) {
  Plan plan;
  plan.stats.set("message", message);
  fillCommonStatistics(plan, scenario, algorithm, false, runtime, false);
  return plan;
}

void checkSupported(const Planner& planner, const Scenario& scenario) {
  const double limit = planner.maxRadius();
  for (const Agent& a : scenario.agents) {
    if (a.radius > limit) {
      throw InputError("agent '" + a.name + "'",
                       "radius " + yamlutil::formatNumber(a.radius) + " is above the " +
                           yamlutil::formatNumber(limit) + " that " + planner.name() + " supports");
    }
  }
}

}  // namespace wfsim

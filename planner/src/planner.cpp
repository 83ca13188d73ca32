#include "wfsim/planner.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "io/yaml_util.hpp"
#include "planners.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {

const char* statusName(StatusKind kind) {
  switch (kind) {
    case StatusKind::kSolved:
      return "solved";
    case StatusKind::kFailed:
      return "failed";
    case StatusKind::kTimeLimit:
      return "time limit";
    case StatusKind::kMemoryLimit:
      return "memory limit";
    case StatusKind::kNotApplicable:
      return "not applicable";
  }
  return "failed";
}

int exitCodeOf(StatusKind kind) {
  switch (kind) {
    case StatusKind::kSolved:
      return kExitOk;
    case StatusKind::kFailed:
      return kExitPlanningFailed;
    case StatusKind::kTimeLimit:
      return kExitTimeLimit;
    case StatusKind::kMemoryLimit:
      return kExitMemoryLimit;
    case StatusKind::kNotApplicable:
      return kExitBadInput;
  }
  return kExitPlanningFailed;
}

PlannerResult failure(StatusKind kind, std::string message) {
  PlannerResult r;
  r.status = {kind, std::move(message)};
  return r;
}

std::unique_ptr<Planner> makePlanner(const std::string& algorithm) {
  for (const PlannerRegistration& r : kPlanners) {
    if (algorithm == r.name) return r.make();
  }
  std::string known;
  for (const PlannerRegistration& r : kPlanners) {
    known += std::string(known.empty() ? "" : ", ") + r.name;
  }
  throw InputError("--algo", "unknown algorithm '" + algorithm + "' (one of " + known + ")");
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const PlannerRegistration& r : kPlanners) names.emplace_back(r.name);
  return names;
}

ParamValues defaultParams(const std::string& algorithm) {
  return ParamValues(makePlanner(algorithm)->parameters());
}

ParamSpec orderParam() {
  return choiceParam("order", {"fifo", "shortest-first", "longest-first", "random"}, 0,
                     "Priority order of the agents");
}

std::vector<int> priorityOrder(const Scenario& scenario, PriorityOrder kind, std::uint64_t seed) {
  std::vector<int> order(scenario.agents.size());
  std::iota(order.begin(), order.end(), 0);
  if (kind == PriorityOrder::kFifo) return order;
  if (kind == PriorityOrder::kRandom) {
    Rng rng(seed);
    rng.shuffle(order);
    return order;
  }
  std::vector<double> length(order.size());
  GridDistance distance(scenario.map);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Agent& a = scenario.agents[i];
    length[i] = distance(a.goal, a.start) / a.speed;
  }
  const bool shortest = kind == PriorityOrder::kShortestFirst;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return shortest ? length[x] < length[y] : length[x] > length[y];
  });
  return order;
}

Deadline::Deadline(double seconds) : start_(std::chrono::steady_clock::now()), seconds_(seconds) {}

double Deadline::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Deadline::remaining() const {
  return seconds_ - elapsed();
}

std::string Deadline::reachedMessage() const {
  std::ostringstream msg;
  msg << "time limit of " << elapsed() << " s reached";
  return msg.str();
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

ParamSpec realParam(std::string name, double defaultValue, double min, double max, std::string help,
                    bool minExclusive) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = ParamSpec::Type::kReal;
  p.defaultValue = yamlutil::formatNumber(defaultValue);
  p.min = min;
  p.max = max;
  p.minExclusive = minExclusive;
  p.help = std::move(help);
  return p;
}

ParamSpec integerParam(std::string name, long long defaultValue, long long min, long long max,
                       std::string help) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = ParamSpec::Type::kInteger;
  p.defaultValue = std::to_string(defaultValue);
  p.min = static_cast<double>(min);
  p.max = static_cast<double>(max);
  p.help = std::move(help);
  return p;
}

ParamSpec choiceParam(std::string name, std::vector<std::string> choices, std::size_t defaultIndex,
                      std::string help) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = ParamSpec::Type::kChoice;
  p.defaultValue = choices.at(defaultIndex);
  p.choices = std::move(choices);
  p.help = std::move(help);
  return p;
}

namespace {

std::string rangeText(const ParamSpec& p) {
  if (p.type == ParamSpec::Type::kChoice) {
    std::string s;
    for (const std::string& c : p.choices) s += (s.empty() ? "" : ", ") + c;
    return "one of " + s;
  }
  auto bound = [](double x) {
    return std::isinf(x) ? std::string(x > 0 ? "inf" : "-inf") : yamlutil::formatNumber(x);
  };
  return std::string(p.minExclusive ? "(" : "[") + bound(p.min) + ", " + bound(p.max) + "]";
}

// The number a value stands for: the parsed number, or the choice's index. Throws InputError.
double parseValue(const ParamSpec& p, const std::string& value, const std::string& where) {
  if (p.type == ParamSpec::Type::kChoice) {
    const auto it = std::find(p.choices.begin(), p.choices.end(), value);
    if (it == p.choices.end()) {
      throw InputError(where, "'" + value + "' is not " + rangeText(p));
    }
    return static_cast<double>(it - p.choices.begin());
  }
  double x = 0.0;
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, x);
  const bool whole = p.type != ParamSpec::Type::kInteger || x == std::floor(x);
  if (value.empty() || ec != std::errc() || ptr != end || !std::isfinite(x) || !whole) {
    throw InputError(where,
                     "'" + value + "' is not " +
                         (p.type == ParamSpec::Type::kInteger ? "a whole number" : "a number"));
  }
  if (x < p.min || x > p.max || (p.minExclusive && x == p.min)) {
    throw InputError(where, value + " is outside " + rangeText(p));
  }
  return x;
}

}  // namespace

ParamValues::ParamValues(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {
  for (const ParamSpec& p : specs_) {
    text_.push_back(p.defaultValue);
    number_.push_back(parseValue(p, p.defaultValue, "default of " + p.name));
  }
}

bool ParamValues::declares(const std::string& key) const {
  return std::any_of(specs_.begin(), specs_.end(),
                     [&](const ParamSpec& p) { return p.name == key; });
}

void ParamValues::set(const std::string& key, const std::string& value, const std::string& where) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].name != key) continue;
    number_[i] = parseValue(specs_[i], value, where.empty() ? "--param " + key : where);
    text_[i] = value;
    return;
  }
  std::string known;
  for (const ParamSpec& p : specs_) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(
      "--param " + key,
      "unknown parameter (" + (known.empty() ? "this planner has none" : "one of " + known) + ")");
}

std::size_t ParamValues::find(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].name == name) return i;
  }
  throw std::logic_error("parameter '" + name + "' is not declared");
}

double ParamValues::real(const std::string& name) const {
  return number_[find(name)];
}

long long ParamValues::integer(const std::string& name) const {
  return static_cast<long long>(number_[find(name)]);
}

std::size_t ParamValues::choiceIndex(const std::string& name) const {
  return static_cast<std::size_t>(number_[find(name)]);
}

const std::string& ParamValues::text(const std::string& name) const {
  return text_[find(name)];
}

namespace {

// Empty when the planner's model covers every agent's radius.
std::string unsupportedRadius(const Planner& planner, const Scenario& scenario) {
  const double limit = planner.maxRadius();
  for (const Agent& a : scenario.agents) {
    if (a.radius > limit) {
      return "agent '" + a.name + "': radius " + yamlutil::formatNumber(a.radius) +
             " is above the " + yamlutil::formatNumber(limit) + " that " + planner.name() +
             " supports";
    }
  }
  return "";
}

}  // namespace

Evaluation runPlanner(Planner& planner, const Scenario& scenario, const ParamValues& params,
                      double timeLimit) {
  PlannerResult result;
  double runtime = 0.0;
  if (std::string problem = unsupportedRadius(planner, scenario); !problem.empty()) {
    result = failure(StatusKind::kNotApplicable, std::move(problem));
  } else {
    const Deadline deadline(timeLimit);
    result = planner.solve(scenario, params, deadline);
    runtime = deadline.elapsed();
    if (result.status.solved() && runtime > timeLimit) {
      result.status = {StatusKind::kTimeLimit, "finished after the time limit"};
    }
  }
  Evaluation ev{std::move(result.status), std::move(result.plan), runtime, lowerBounds(scenario),
                std::nullopt};
  if (planner.anyAngle()) ev.anyAngleBounds = anyAngleLowerBounds(scenario);
  if (!ev.status.solved()) ev.plan.schedule.clear();
  Statistics stats;
  stats.set("status", std::string(statusName(ev.status.kind)));
  if (!ev.status.solved()) stats.set("message", ev.status.message);
  stats.set("time_limit_hit", ev.status.kind == StatusKind::kTimeLimit);
  stats.set("memory_limit_hit", ev.status.kind == StatusKind::kMemoryLimit);
  for (const ParamSpec& p : params.specs()) {
    if (p.type == ParamSpec::Type::kChoice) {
      stats.set(p.name, params.text(p.name));
    } else if (p.type == ParamSpec::Type::kInteger) {
      stats.set(p.name, params.integer(p.name));
    } else {
      stats.set(p.name, params.real(p.name));
    }
  }
  for (const auto& [key, value] : ev.plan.stats.items()) {
    if (!stats.find(key)) stats.set(key, value);
  }
  ev.plan.stats = std::move(stats);
  fillCommonStatistics(ev.plan, scenario, planner.name(), ev.status.solved(), runtime,
                       &ev.lowerBounds, ev.anyAngleBounds ? &*ev.anyAngleBounds : nullptr);
  return ev;
}

Evaluation runPlanner(const std::string& algorithm, const Scenario& scenario, double timeLimit) {
  auto planner = makePlanner(algorithm);
  return runPlanner(*planner, scenario, ParamValues(planner->parameters()), timeLimit);
}

}  // namespace wfsim

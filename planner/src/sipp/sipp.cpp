// Prioritized planning with SIPP: C-SIPP(m) and AA-SIPP(m) (Yakovlev & Andreychuk 2017), with
// the start reservations of revised prioritized planning (Cap et al. 2015) and optional
// re-prioritisation when an agent fails.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "planners.hpp"
#include "sipp_geometry.hpp"
#include "sipp_search.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {

namespace {

using sipp::SearchResult;

enum class Reschedule { kNone, kRuleBased, kRandom };

// One pass over a priority order.
struct Attempt {
  SearchResult::Status status = SearchResult::Status::kFound;
  int failedAt = -1;  // position in the order of the agent that found no trajectory
  std::vector<Trajectory> trajectories;
  std::vector<long long> expansions;  // by agent
  long long totalExpansions = 0;
  long long totalIntervals = 0;
};

class SippPlanner : public Planner {
 public:
  explicit SippPlanner(bool anyAngle) : anyAngle_(anyAngle) {}
  std::string name() const override { return anyAngle_ ? "aa-sipp" : "c-sipp"; }
  bool anyAngle() const override { return anyAngle_; }
  std::vector<ParamSpec> parameters() const override {
    return {orderParam(), choiceParam("reschedule", {"none", "rule-based", "random"}, 0,
                                      "Re-prioritisation when an agent finds no trajectory")};
  }

  PlannerResult solve(const Scenario& scenario, const ParamValues& params,
                      const Deadline& deadline) override {
    const Reschedule mode = params.choice<Reschedule>("reschedule");
    std::vector<int> order =
        priorityOrder(scenario, params.choice<PriorityOrder>("order"), params.seed);
    const int n = static_cast<int>(scenario.agents.size());
    // A different stream from the one --order random drew from.
    Rng rng(params.seed ^ 0x5deece66dULL);
    sipp::SafeIntervalSpace space(scenario.map);
    sipp::SippSearch search(scenario.map, anyAngle_);
    long long expansions = 0, intervals = 0;
    const int maxAttempts = mode == Reschedule::kNone ? 1 : 4 * n + 10;
    for (int attempt = 0;; ++attempt) {
      Attempt a = plan(scenario, order, space, search, deadline);
      expansions += a.totalExpansions;
      intervals += a.totalIntervals;
      if (a.status == SearchResult::Status::kFound) {
        Plan result;
        for (int i = 0; i < n; ++i) {
          AgentPlan agent{scenario.agents[i].name, std::move(a.trajectories[i]), {}};
          agent.stats.set("expansions", a.expansions[i]);
          result.schedule.push_back(std::move(agent));
        }
        setStats(result, expansions, intervals, attempt);
        return {{StatusKind::kSolved, ""}, std::move(result)};
      }
      const int failed = a.failedAt >= 0 ? order[a.failedAt] : -1;
      const std::string who =
          failed >= 0 ? "agent '" + scenario.agents[failed].name + "'" : "the planner";
      if (a.status == SearchResult::Status::kTimeLimit) {
        return stopped(StatusKind::kTimeLimit,
                       "time limit hit while planning " + who + " (attempt " +
                           std::to_string(attempt + 1) + ")",
                       expansions, intervals, attempt);
      }
      std::string message = who + " (priority " + std::to_string(a.failedAt + 1) + " of " +
                            std::to_string(n) + ") found no trajectory";
      // First in the order, the agent faced only reserved starts: no order can help it.
      if (mode == Reschedule::kNone || attempt + 1 >= maxAttempts ||
          (mode == Reschedule::kRuleBased && a.failedAt == 0)) {
        if (mode != Reschedule::kNone) {
          message += " after " + std::to_string(attempt + 1) + " orders";
        }
        return stopped(StatusKind::kFailed, message, expansions, intervals, attempt);
      }
      if (mode == Reschedule::kRuleBased) {
        order.erase(order.begin() + a.failedAt);
        order.insert(order.begin(), failed);
      } else {
        rng.shuffle(order);
      }
    }
  }

 private:
  Attempt plan(const Scenario& scenario, const std::vector<int>& order,
               sipp::SafeIntervalSpace& space, sipp::SippSearch& search,
               const Deadline& deadline) const {
    const GridMap& map = scenario.map;
    const std::size_t n = scenario.agents.size();
    Attempt a;
    a.trajectories.resize(n);
    a.expansions.assign(n, 0);
    MotionIndex index(map.width(), map.height());
    sipp::ReservedDiscs reserved(map);
    for (const Agent& agent : scenario.agents) reserved.reserve(agent.start, agent.radius);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const int i = order[k];
      const Agent& agent = scenario.agents[i];
      if (deadline.passed()) {
        a.status = SearchResult::Status::kTimeLimit;
        a.failedAt = static_cast<int>(k);
        return a;
      }
      reserved.release(agent.start);
      space.reset(index, reserved, agent.radius, agent.speed);
      SearchResult r = search.run(space, agent.start, agent.goal, deadline);
      a.expansions[i] = r.expansions;
      a.totalExpansions += r.expansions;
      a.totalIntervals += r.intervals;
      if (r.status != SearchResult::Status::kFound) {
        a.status = r.status;
        a.failedAt = static_cast<int>(k);
        return a;
      }
      const Trajectory fixed = anyAngle_ ? sipp::densified(r.trajectory) : r.trajectory;
      index.add(i, fixed, agent.radius);
      a.trajectories[i] = std::move(r.trajectory);
    }
    return a;
  }

  static void setStats(Plan& plan, long long expansions, long long intervals, int reschedules) {
    plan.stats.set("expansions", expansions);
    plan.stats.set("safe_intervals", intervals);
    plan.stats.set("reschedules", static_cast<long long>(reschedules));
  }

  static PlannerResult stopped(StatusKind kind, std::string message, long long expansions,
                               long long intervals, int reschedules) {
    PlannerResult r = failure(kind, std::move(message));
    setStats(r.plan, expansions, intervals, reschedules);
    return r;
  }

  bool anyAngle_;
};

}  // namespace

std::unique_ptr<Planner> makeSippPlanner(bool anyAngle) {
  return std::make_unique<SippPlanner>(anyAngle);
}

}  // namespace wfsim

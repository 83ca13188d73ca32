#include "fallback.hpp"

#include "wfsim/grid_search.hpp"

namespace wfsim {

RepairFallback::RepairFallback(const Scenario& scenario, const MotionIndex& index, bool anyAngle,
                               double factor)
    : scenario_(scenario),
      index_(index),
      factor_(factor),
      reserved_(scenario.map),
      space_(scenario.map),
      search_(scenario.map, anyAngle),
      replaced_(scenario.agents.size(), 0) {
  for (const Agent& a : scenario.agents) reserved_.reserve(a.start, a.radius);
}

void RepairFallback::apply(int i, const std::vector<Cell>& path, Trajectory& tr,
                           const Deadline& deadline) {
  const Agent& agent = scenario_.agents[i];
  reserved_.release(agent.start);
  const double travel = pathLength(path) / agent.speed;
  const double arrival = tr.endTime();
  if (path.size() < 2 || arrival <= factor_ * travel) return;
  ++triggered_;
  space_.reset(index_, reserved_, agent.radius, agent.speed);
  // Only an arrival before the repaired one is of use: the search stops once it cannot beat it.
  search_.setArrivalBound(arrival);
  sipp::SearchResult r = search_.run(space_, agent.start, agent.goal, deadline);
  expansions_ += r.expansions;
  if (r.status != sipp::SearchResult::Status::kFound || r.trajectory.endTime() >= arrival) return;
  savedTime_ += arrival - r.trajectory.endTime();
  ++replacedCount_;
  replaced_[i] = 1;
  tr = std::move(r.trajectory);
}

void RepairFallback::record(Plan& plan) const {
  plan.stats.set("fallback_triggered", triggered_);
  plan.stats.set("fallback_replaced", replacedCount_);
  plan.stats.set("fallback_expansions", expansions_);
  plan.stats.set("fallback_time_saved", savedTime_);
  for (std::size_t i = 0; i < replaced_.size(); ++i) {
    if (replaced_[i]) plan.schedule[i].stats.set("fallback", true);
  }
}

}  // namespace wfsim

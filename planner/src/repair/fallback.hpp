#pragma once

// An option of C-Repair and AA-Repair (not in the paper): an agent whose wait adjustment makes it
// arrive much later than its path's travel time is planned again by the safe-interval search of
// C-SIPP / AA-SIPP against the same fixed trajectories, and the earlier arrival is kept. On dense
// floors the repaired agents wait at their starts for whole lanes to clear (README, "The repair
// planners' collapse on dense floors"); a search in space and time can take another way round.

#include <vector>

#include "../sipp/sipp_geometry.hpp"
#include "../sipp/sipp_search.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {

class RepairFallback {
 public:
  // `index` holds the trajectories fixed so far (the repair loop's); `factor` is the parameter K.
  RepairFallback(const Scenario& scenario, const MotionIndex& index, bool anyAngle, double factor);

  // Called for every agent in priority order, before its trajectory is fixed, with the repaired
  // trajectory `tr` of its egocentric path. Replaces `tr` by the safe-interval search's when the
  // repaired arrival exceeds K times the path's travel time and the search arrives earlier;
  // otherwise (also when the search fails or runs out of time) `tr` stays.
  void apply(int agent, const std::vector<Cell>& path, Trajectory& tr, const Deadline& deadline);

  // The counts: plan-wide, and per agent for those planned by the search.
  void record(Plan& plan) const;

 private:
  const Scenario& scenario_;
  const MotionIndex& index_;
  double factor_;
  // The starts of the agents not yet planned are resting discs the search must keep clear of: a
  // later agent waits at its start, which every egocentric path avoids (revised prioritized
  // planning, as in C-SIPP(m)). Their goals need no reservation: everyone fixed comes to rest at
  // its own goal, so a goal is free for good after a finite time.
  sipp::ReservedDiscs reserved_;
  sipp::SafeIntervalSpace space_;
  sipp::SippSearch search_;
  std::vector<std::uint8_t> replaced_;  // by agent
  long long triggered_ = 0;             // agents whose repaired arrival hit the trigger
  long long replacedCount_ = 0;
  long long expansions_ = 0;
  double savedTime_ = 0.0;  // sum of the arrivals gained
};

}  // namespace wfsim

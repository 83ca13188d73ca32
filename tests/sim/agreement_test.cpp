#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "wfsim/sim/faults.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::sim {
namespace {

// Valid plans with one robot delayed at random: the validator (exact, continuous time) and the
// simulation (Box2D samples at 240 Hz, tolerance 1e-4) must tell the same story.
//
// They measure different things near the threshold, so the comparison is made sound with the
// deepest overlap of the delayed plan, computed exactly here:
// - sampled positions lie on the reference, so the simulation never sees more than that depth
//   (up to float rounding): no validator conflict means no contact, and every contact's depth is
//   bounded by it;
// - the samples are 1/hz apart and the depth changes at most at the closing speed, so a depth
//   beyond tolerance + closing speed / (2 hz) must be seen;
// - between the validator's 1e-6 and that bound either answer is right.
TEST(Agreement, DelayedPlansConflictExactlyWhenTheSimulationRecordsAContact) {
  const int instances = testing::sanitized() ? 3 : 8;
  const int delaysPerInstance = testing::sanitized() ? 4 : 8;
  constexpr double kFloat = 2e-5;  // Box2D's float positions on a small map
  Rng rng(99);
  int conflicting = 0, clean = 0, banded = 0;
  for (int inst = 0; inst < instances; ++inst) {
    const GridMap map = testing::pillarMap(11, 11, 0.6, rng);
    const Scenario s = generateWellFormed(map, "", 7, 1000 + inst, Layout::kRandom);
    const Plan plan = testing::shiftedPlan(s, 0.5);
    ASSERT_TRUE(validatePlan(s, plan).valid());
    for (int k = 0; k < delaysPerInstance; ++k) {
      SimOptions o;
      const int who = static_cast<int>(rng.below(s.agents.size()));
      o.delays = {{who, rng.uniform(0.0, plan.schedule[who].trajectory.arrivalTime()),
                   rng.uniform(0.0, 4.0)}};
      const Plan delayed = applyFaults(plan, o);
      const ValidationReport v = validatePlan(s, delayed);
      ASSERT_TRUE(v.errors.empty());
      const SimResult r = simulate(s, plan, o);

      double deepest = -kInfinity;  // over all robot pairs
      for (std::size_t i = 0; i < s.agents.size(); ++i) {
        for (std::size_t j = i + 1; j < s.agents.size(); ++j) {
          deepest = std::max(
              deepest, testing::maxPairDepth(delayed.schedule[i].trajectory, s.agents[i].radius,
                                             delayed.schedule[j].trajectory, s.agents[j].radius));
        }
      }
      // The oracle and the validator agree on whether there is a conflict at all.
      ASSERT_EQ(!v.conflicts.empty(), deepest > kContactTolerance) << "deepest " << deepest;
      EXPECT_EQ(r.wallContacts, 0);  // a delay never changes where a robot goes

      double simDeepest = -kInfinity;
      for (const ContactRecord& c : r.contacts) simDeepest = std::max(simDeepest, c.maxDepth);
      const double closing = 2 * kDefaultSpeed;
      const double band = o.tolerance + closing / (2 * o.hz) + kFloat;
      if (v.conflicts.empty()) {
        EXPECT_EQ(r.robotContacts, 0) << "instance " << inst << " delay " << k;
        ++clean;
      } else {
        EXPECT_LE(simDeepest, deepest + kFloat);
        if (deepest > band) {
          EXPECT_GT(r.robotContacts, 0) << "deepest " << deepest;
          EXPECT_GT(simDeepest, deepest - (band - o.tolerance));
          ++conflicting;
        } else {
          ++banded;
        }
      }
      // Whenever the simulation records a contact, the validator has a conflict.
      if (r.robotContacts > 0) {
        EXPECT_FALSE(v.conflicts.empty());
      }
    }
  }
  // The draws must exercise both sides.
  EXPECT_GT(conflicting, 0);
  EXPECT_GT(clean, 0);
  RecordProperty("conflicting", conflicting);
  RecordProperty("clean", clean);
  RecordProperty("banded", banded);
}

// A graze of chosen depth: the simulation's answer flips at its own tolerance, the validator's
// at kContactTolerance; in between only the validator reports it.
TEST(Agreement, TheBandBetweenTheTolerancesIsWhereOnlyTheValidatorReports) {
  const Scenario s = testing::openScenario(4, 1, {{{0, 0}, {0, 0}}, {{3, 0}, {3, 0}}});
  for (double overlap : {0.0, 5e-7, 2e-6, 5e-5, 2e-4, 1e-2}) {
    const Plan p = testing::approachPlan(s, overlap);
    const bool validatorSees = !validatePlan(s, p).conflicts.empty();
    EXPECT_EQ(validatorSees, overlap > kContactTolerance) << overlap;
    SimOptions o;
    EXPECT_EQ(simulate(s, p, o).robotContacts > 0, overlap > o.tolerance) << overlap;
    // Run at the validator's tolerance and the simulation agrees with it too, where float
    // positions can resolve it (small coordinates here).
    o.tolerance = kContactTolerance;
    EXPECT_EQ(simulate(s, p, o).robotContacts > 0, validatorSees) << overlap;
  }
}

}  // namespace
}  // namespace wfsim::sim

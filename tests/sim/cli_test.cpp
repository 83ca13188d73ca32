#include <gtest/gtest.h>

#include <fstream>

#include "../test_util.hpp"
#include "sim_test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {
namespace {

using testing::runWfsim;

// A corridor scenario and two plans: one in which the robots take turns, one head-on.
class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = testing::openScenario(5, 3, {{{0, 0}, {4, 0}}, {{4, 2}, {0, 2}}});
    {
      std::ofstream out(dir_ / "s.yaml");
      writeScenarioYaml(out, scenario_);
    }
    writePlanFile(
        dir_ / "clear.yaml",
        testing::withStatistics(testing::planOf(
            scenario_, {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}, {{0, Vec2(4, 2)}, {4, Vec2(0, 2)}}})));
    // Both cross the middle row at x = 2 at the same time.
    writePlanFile(
        dir_ / "crash.yaml",
        testing::withStatistics(testing::planOf(
            scenario_, {{{0, Vec2(0, 0)}, {1, Vec2(0, 1)}, {5, Vec2(4, 1)}, {6, Vec2(4, 0)}},
                        {{0, Vec2(4, 2)}, {1, Vec2(4, 1)}, {5, Vec2(0, 1)}, {6, Vec2(0, 2)}}})));
  }
  std::string args(const std::string& plan, const std::string& more = "") const {
    return "simulate " + (dir_ / "s.yaml").string() + " " + (dir_ / plan).string() + " " + more;
  }

  testing::TempDir dir_;
  Scenario scenario_;
};

TEST_F(SimulateCli, PrintsASummaryWithTheContactCount) {
  const auto clear = runWfsim(args("clear.yaml"));
  EXPECT_EQ(clear.exitCode, 0) << clear.out;
  EXPECT_NE(clear.out.find("0 contacts"), std::string::npos) << clear.out;
  const auto crash = runWfsim(args("crash.yaml"));
  EXPECT_EQ(crash.exitCode, 0) << crash.out;
  EXPECT_NE(crash.out.find("1 contacts (1 robot-robot, 0 robot-wall)"), std::string::npos)
      << crash.out;
}

TEST_F(SimulateCli, FailOnContactExitsWithThree) {
  EXPECT_EQ(runWfsim(args("crash.yaml", "--fail-on-contact")).exitCode, kExitConflict);
  EXPECT_EQ(runWfsim(args("clear.yaml", "--fail-on-contact")).exitCode, kExitOk);
  EXPECT_EQ(runWfsim(args("crash.yaml", "--fail-on-contact --mode physical")).exitCode,
            kExitConflict);
}

TEST_F(SimulateCli, WritesTheResultFile) {
  const auto r = runWfsim(args("crash.yaml", "--hz 120 -o " + (dir_ / "r.yaml").string()));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const SimResult back = readSimResultFile(dir_ / "r.yaml", scenario_);
  EXPECT_EQ(back.robotContacts, 1);
  EXPECT_EQ(back.hz, 120.0);
  EXPECT_EQ(back.steps, 720);
  ASSERT_EQ(back.contacts.size(), 1u);
  EXPECT_NEAR(back.contacts[0].position.x(), 2.0, 1e-3);
}

TEST_F(SimulateCli, DelaysAndSlowdownsBreakATimedPlan) {
  // Robot a1 waits, a0 passes first; delaying a0 makes them meet.
  writePlanFile(
      dir_ / "turns.yaml",
      testing::withStatistics(testing::planOf(
          scenario_, {{{0, Vec2(0, 0)}, {1, Vec2(0, 1)}, {5, Vec2(4, 1)}, {6, Vec2(4, 0)}},
                      {{0, Vec2(4, 2)},
                       {6, Vec2(4, 2)},
                       {7, Vec2(4, 1)},
                       {11, Vec2(0, 1)},
                       {12, Vec2(0, 2)}}})));
  EXPECT_EQ(runWfsim(args("turns.yaml", "--fail-on-contact")).exitCode, kExitOk);
  EXPECT_EQ(runWfsim(args("turns.yaml", "--fail-on-contact --delay a0:2:4")).exitCode,
            kExitConflict);
  EXPECT_EQ(runWfsim(args("turns.yaml", "--fail-on-contact --delay 0:2:4")).exitCode,
            kExitConflict);
  EXPECT_EQ(
      runWfsim(args("turns.yaml", "--fail-on-contact --delay a0:2:4 --delay a1:0:4")).exitCode,
      kExitOk);
  // Slowing every robot alike keeps the plan collision-free; slowing a0 alone breaks it.
  EXPECT_EQ(runWfsim(args("turns.yaml", "--fail-on-contact --slowdown 1:2.5:1")).exitCode, kExitOk);
  std::uint64_t seed = 1;
  for (;; ++seed) {
    Rng rng(seed);  // the draws applyFaults makes, in scenario order
    const double first = rng.uniform(), second = rng.uniform();
    if (first < 0.5 && second >= 0.5) break;
  }
  EXPECT_EQ(
      runWfsim(args("turns.yaml", "--fail-on-contact --slowdown 0.5:2.5:" + std::to_string(seed)))
          .exitCode,
      kExitConflict);
}

TEST_F(SimulateCli, BadInputIsOneLineAndExitTwo) {
  for (const std::string bad :
       {"--hz 0", "--hz abc", "--mode sideways", "--tolerance -1", "--delay a0:1",
        "--delay nobody:1:2", "--delay a0:x:2", "--delay a0:1:-2", "--slowdown 2:2:1",
        "--slowdown 0.5:0.5:1", "--slowdown 0.5:2", "--slowdown 0.5:2:-1", "--bogus"}) {
    const auto r = runWfsim(args("clear.yaml", bad));
    EXPECT_EQ(r.exitCode, kExitBadInput) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << bad << ": " << r.out;
  }
  const auto missing = runWfsim(args("nothing.yaml"));
  EXPECT_EQ(missing.exitCode, kExitBadInput) << missing.out;
  // A plan for other agents.
  writePlanFile(dir_ / "other.yaml", testing::withStatistics(testing::planOf(
                                         testing::openScenario(5, 3, {{{0, 0}, {4, 0}}}),
                                         {{{0, Vec2(0, 0)}, {4, Vec2(4, 0)}}})));
  EXPECT_EQ(runWfsim(args("other.yaml")).exitCode, kExitBadInput);
  // A result that cannot be written leaves nothing behind.
  const auto unwritable = runWfsim(args("clear.yaml", "-o /nonexistent-dir/r.yaml"));
  EXPECT_EQ(unwritable.exitCode, kExitBadInput) << unwritable.out;
}

// Issue 33, 4: an ordered run that reaches the step limit (its holds make it longer than the
// schedule the up-front bound counts) exits 7, and says so; its result and executed plan are
// still written, the plan's statistics those of its schedule.
TEST(SimulateUnfinished, ExitsSevenAndItsExecutedPlanAgreesWithItsSchedule) {
  const auto bad = testing::sourceDir() / "tests" / "data" / "bad";
  testing::TempDir dir;
  const std::string files = "simulate '" + (bad / "good.yaml").string() + "' '" +
                            (bad / "plan-good.yaml").string() + "' --execution ordered ";
  // agent1 stops at t = 1 for 3 s; agent0, held behind it, arrives at 8.1 s, one step after the
  // 8 s of agent1's own schedule, which the bound of 81 steps at 10 Hz admits.
  const std::string run = files + "--delay agent1:1:3 --hz 10 --executed-plan '" +
                          (dir / "ex.yaml").string() + "' -o '" + (dir / "r.yaml").string() + "'";
  const auto r = runWfsim(run + " --max-steps 81");
  EXPECT_EQ(r.exitCode, kExitUnfinished) << r.out;
  EXPECT_NE(r.out.find("wfsim: the run did not finish: it reached the step limit of 81 "
                       "(--max-steps) at t = 8 s with 1 of 2 robots short of their goals"),
            std::string::npos)
      << r.out;
  const SimResult result = readSimResultFile(dir / "r.yaml", loadScenario(bad / "good.yaml"));
  EXPECT_EQ(result.unfinished, Unfinished::kStepLimit);
  EXPECT_FALSE(result.allReached);
  // The executed plan: its statistics agree with its schedule (validate warns of none), and it
  // is refused only for the robot short of its goal.
  const auto v = runWfsim("validate '" + (bad / "good.yaml").string() + "' '" +
                          (dir / "ex.yaml").string() + "'");
  EXPECT_EQ(v.exitCode, kExitConflict) << v.out;
  EXPECT_NE(v.out.find("agent 'agent0' ends at"), std::string::npos) << v.out;
  EXPECT_EQ(v.out.find("statistics"), std::string::npos) << v.out;
  const Plan executed = readPlanFile(dir / "ex.yaml");
  EXPECT_EQ(executed.stats.number("flowtime"), flowtimeOf(executed));
  EXPECT_EQ(executed.stats.number("makespan"), makespanOf(executed));
  EXPECT_EQ(result.executedFlowtime, flowtimeOf(executed));
  // With room for the holds it finishes.
  EXPECT_EQ(runWfsim(run + " --max-steps 82").exitCode, kExitOk);
}

}  // namespace
}  // namespace wfsim::sim

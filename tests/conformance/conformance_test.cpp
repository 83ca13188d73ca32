// One suite for every registered planner (after OMPL's planner test): it iterates the planner
// table, so a new planner is checked here without an edit. Small random well-formed instances
// checked by the validator and the dense sampled oracle, determinism for a seed, the time limit,
// a failure that names the agent, and the declared parameters.

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "oracle.hpp"
#include "run_planner.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

class Conformance : public ::testing::TestWithParam<std::string> {};

// A small open map with scattered obstacles; generateWellFormed draws the endpoints.
GridMap smallMap(Rng& rng) {
  GridMap map(10 + static_cast<int>(rng.below(5)), 8 + static_cast<int>(rng.below(5)));
  for (int y = 1; y < map.height() - 1; y += 3) {
    for (int x = 1; x < map.width() - 1; ++x) {
      if (rng.uniform() < 0.3) map.setBlocked({x, y}, true);
    }
  }
  return map;
}

TEST_P(Conformance, RandomWellFormedInstancesGiveValidPlans) {
  Rng rng(2024);
  const int instances = testing::sanitized() ? 3 : 8;
  int planned = 0;
  for (int k = 0; k < instances; ++k) {
    const GridMap map = smallMap(rng);
    const int n = 2 + static_cast<int>(rng.below(6));
    Scenario s;
    try {
      s = generateWellFormed(map, "", n, rng.next(), Layout::kRandom);
    } catch (const InputError&) {
      continue;  // too crowded a map for n well-formed agents
    }
    SCOPED_TRACE("instance " + std::to_string(k) + ", " + std::to_string(n) + " agents");
    const Evaluation run = testing::runAlgo(GetParam(), s, {}, 1, 60.0);
    ASSERT_TRUE(run.status.solved()) << run.status.message;
    ASSERT_EQ(run.plan.schedule.size(), s.agents.size());
    const ValidationReport report = validatePlan(s, run.plan);
    EXPECT_TRUE(report.valid()) << (report.conflicts.empty() ? ""
                                                             : describe(report.conflicts[0], s));
    const testing::SampledReport oracle = testing::sampledCheck(s, run.plan);
    EXPECT_LT(oracle.worstDepth, 1e-4) << oracle.where;
    // The driver's common figures agree with the plan.
    EXPECT_DOUBLE_EQ(run.plan.stats.number("flowtime"), flowtimeOf(run.plan));
    EXPECT_DOUBLE_EQ(run.plan.stats.number("lb_flowtime"), run.lowerBounds.flowtime);
    EXPECT_EQ(run.plan.stats.number("runtime"), run.runtime);
    // No plan beats the shortest any-angle paths, and an any-angle planner is measured by them.
    const LowerBounds anyAngle = anyAngleLowerBounds(s);
    EXPECT_GE(flowtimeOf(run.plan), anyAngle.flowtime - 1e-9);
    EXPECT_GE(makespanOf(run.plan), anyAngle.makespan - 1e-9);
    EXPECT_LE(anyAngle.flowtime, run.lowerBounds.flowtime + 1e-9);
    EXPECT_EQ(run.anyAngleBounds.has_value(), makePlanner(GetParam())->anyAngle());
    if (run.anyAngleBounds) {
      EXPECT_DOUBLE_EQ(run.plan.stats.number("lb_flowtime_any_angle"), anyAngle.flowtime);
      EXPECT_DOUBLE_EQ(run.plan.stats.number("flowtime_ratio_any_angle"),
                       flowtimeOf(run.plan) / anyAngle.flowtime);
    } else {
      EXPECT_EQ(run.plan.stats.find("lb_flowtime_any_angle"), nullptr);
    }
    ++planned;
  }
  EXPECT_GE(planned, instances / 2);
}

// The schedule alone: the timings differ from run to run, and only the command records its source.
std::string scheduleText(Plan plan) {
  plan.stats = Statistics{};
  plan.source = PlanSource{};
  std::ostringstream out;
  writePlanYaml(out, plan);
  return out.str();
}

TEST_P(Conformance, SameSeedSamePlan) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "warehouse-70x46.map");
  const Scenario s = generateWellFormed(map, "warehouse-70x46.map", 25, 5, Layout::kRandom);
  const Evaluation a = testing::runAlgo(GetParam(), s, {}, 7);
  const Evaluation b = testing::runAlgo(GetParam(), s, {}, 7);
  ASSERT_TRUE(a.status.solved()) << a.status.message;
  EXPECT_EQ(scheduleText(a.plan), scheduleText(b.plan));
}

TEST_P(Conformance, TinyTimeLimitGivesTheTimeLimitStatus) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "warehouse-70x46.map");
  const Scenario s = generateWellFormed(map, "warehouse-70x46.map", 100, 1, Layout::kRandom);
  const auto start = std::chrono::steady_clock::now();
  const Evaluation run = testing::runAlgo(GetParam(), s, {}, 1, 1e-6);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.status.kind, StatusKind::kTimeLimit) << run.status.message;
  EXPECT_FALSE(run.status.message.empty());
  EXPECT_TRUE(run.plan.schedule.empty());
  EXPECT_LT(took, 5.0);  // loose: a busy machine; a hang would take far longer
  EXPECT_EQ(run.plan.stats.number("time_limit_hit"), 1.0);
}

// Agent "walled" cannot reach its goal: the wall splits the map. The failure is a planning
// failure (not a crash, not a hang) whose message names the agent.
TEST_P(Conformance, UnreachableGoalFailsNamingTheAgent) {
  Scenario s;
  s.map = GridMap(7, 3);
  for (int y = 0; y < 3; ++y) s.map.setBlocked({3, y}, true);
  s.agents.push_back({"free", {0, 0}, {2, 2}});
  s.agents.push_back({"walled", {0, 2}, {6, 0}});
  const Evaluation run = testing::runAlgo(GetParam(), s, {}, 1, 30.0);
  EXPECT_EQ(run.status.kind, StatusKind::kFailed) << run.status.message;
  EXPECT_NE(run.status.message.find("'walled'"), std::string::npos) << run.status.message;
  EXPECT_EQ(run.plan.stats.find("message") != nullptr, true);
}

// Every declared parameter: its default parses and lies in its range, `--help-params` lists it,
// and setting it to its default on the command line plans as without it.
TEST_P(Conformance, DeclaredParametersAreListedAndAccepted) {
  const auto planner = makePlanner(GetParam());
  const std::vector<ParamSpec> specs = planner->parameters();
  const ParamValues defaults(specs);  // throws if a default is out of its own range
  const auto help = testing::runWfsim("plan --algo " + GetParam() + " --help-params");
  ASSERT_EQ(help.exitCode, 0) << help.out;
  std::string settings;
  for (const ParamSpec& p : specs) {
    EXPECT_NE(help.out.find("  " + p.name + " ("), std::string::npos) << p.name << help.out;
    EXPECT_FALSE(p.help.empty()) << p.name;
    if (p.type == ParamSpec::Type::kChoice) {
      EXPECT_FALSE(p.choices.empty()) << p.name;
    }
    settings += " --param " + p.name + "=" + p.defaultValue;
  }
  // The bad-input corpus's small well-formed scenario; the plan is written in a folder of ours.
  testing::TempDir dir;
  const std::string scenario = (testing::sourceDir() / "tests/data/bad/good.yaml").string();
  const auto set = testing::runWfsim(
      "plan " + scenario + " --algo " + GetParam() + settings + " -o b.yaml", dir.path().string());
  ASSERT_EQ(set.exitCode, 0) << set.out;
  const Evaluation plain = testing::runAlgo(GetParam(), loadScenario(scenario));
  EXPECT_EQ(scheduleText(plain.plan), scheduleText(readPlanFile(dir / "b.yaml")));
  const auto unknown = testing::runWfsim(
      "plan " + scenario + " --algo " + GetParam() + " --param no_such_parameter=1",
      dir.path().string());
  EXPECT_EQ(unknown.exitCode, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("--param no_such_parameter"), std::string::npos) << unknown.out;
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, Conformance, ::testing::ValuesIn(plannerNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = std::isalnum(c) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace wfsim

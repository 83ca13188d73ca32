// Lifelong operation: Token Passing over task streams, for every single-robot planner.

#include <gtest/gtest.h>

#include <sstream>

#include "oracle.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;
using testing::TempDir;
using testing::writeText;

const std::vector<std::string> kPlanners = {"c-repair", "aa-repair", "c-sipp", "aa-sipp"};

// A small warehouse: two rows of shelves in the middle, margins left and right.
GridMap smallWarehouse(int shelfLength) {
  const int w = shelfLength + 8, h = 7;
  GridMap map(w, h);
  for (int x = 4; x < 4 + shelfLength; ++x) {
    map.setBlocked({x, 2}, true);
    map.setBlocked({x, 4}, true);
  }
  return map;
}

// Every task delivered, in order release <= assigned <= picked up < delivered, the robot at the
// pickup and the delivery at those times; the plan valid in closed form and by dense sampling.
void expectServed(const Scenario& s, const LifelongRun& run, const std::string& what) {
  ASSERT_TRUE(run.complete) << what << ": " << run.message;
  ASSERT_EQ(run.log.size(), s.tasks.size());
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const TaskRecord& r = run.log[i];
    const Task& t = s.tasks[i];
    ASSERT_GE(r.robot, 0) << what << " " << t.name;
    EXPECT_LE(t.release, r.assigned + 1e-12) << what << " " << t.name;
    ASSERT_EQ(r.reached.size(), 2u) << what << " " << t.name;
    EXPECT_LE(r.assigned, r.pickedUp() + 1e-12) << what << " " << t.name;
    EXPECT_LT(r.pickedUp(), r.reached[1]) << what << " " << t.name;
    const Trajectory& tr = run.plan.schedule[r.robot].trajectory;
    EXPECT_LT((tr.positionAt(r.pickedUp()) - centerOf(t.pickup())).norm(), 1e-6) << what << t.name;
    EXPECT_LT((tr.positionAt(r.reached[1]) - centerOf(t.delivery())).norm(), 1e-6)
        << what << t.name;
  }
  EXPECT_EQ(run.metrics.delivered, static_cast<long long>(s.tasks.size()));
  const ValidationReport v = validatePlan(s, run.plan);
  EXPECT_TRUE(v.valid()) << what << ": "
                         << (v.errors.empty()
                                 ? (v.conflicts.empty() ? "" : describe(v.conflicts[0], s))
                                 : v.errors[0]);
  const testing::SampledReport sampled = testing::sampledCheck(s, run.plan, 0.02);
  EXPECT_LE(sampled.worstDepth, 1e-6) << what << ": " << sampled.where;
}

TEST(Lifelong, EveryTaskDeliveredOnRandomWellFormedInstances) {
  const int instances = testing::sanitized() ? 3 : 6;
  for (int seed = 1; seed <= instances; ++seed) {
    Rng rng(seed);
    const GridMap map = smallWarehouse(4 + static_cast<int>(rng.below(4)));
    const int agents = 2 + static_cast<int>(rng.below(4));
    const double rate = 0.2 + rng.uniform() * 2.0;
    const Scenario s = generateLifelong(map, "", agents, agents + 1, 12, rate, seed);
    ASSERT_TRUE(checkWellFormed(s).wellFormed) << checkWellFormed(s).problem;
    for (const std::string& planner : kPlanners) {
      LifelongOptions o;
      o.planner = planner;
      const LifelongRun run = runLifelong(s, o);
      expectServed(s, run, planner + " seed " + std::to_string(seed));
    }
  }
}

// Robot 0 delivers task0 at X = (6, 0) and rests there; task1 delivers to X too and task2 picks
// up at X. Robot 1 may take neither while robot 0's trajectory ends at X: robot 0, free at X,
// takes task2 (its pickup is where it stands) and leaves, and only then robot 1 takes task1.
TEST(Lifelong, TaskAtAnotherRobotsRestingPlaceWaitsUntilItMovesAway) {
  Scenario s;
  s.map = GridMap(9, 3);
  s.lifelong = true;
  s.agents = {{"a", {0, 0}, {0, 0}}, {"b", {0, 2}, {0, 2}}};
  s.parking = {{0, 0}, {0, 2}};
  s.tasks = {{"task0", 0.0, {{2, 0}, {6, 0}}},
             {"task1", 0.5, {{4, 2}, {6, 0}}},
             {"task2", 0.6, {{6, 0}, {2, 2}}}};
  checkTasks(s, "test");
  ASSERT_TRUE(checkWellFormed(s).wellFormed) << checkWellFormed(s).problem;
  for (const std::string& planner : kPlanners) {
    LifelongOptions o;
    o.planner = planner;
    const LifelongRun run = runLifelong(s, o);
    expectServed(s, run, planner);
    EXPECT_EQ(run.log[0].robot, 0) << planner;
    EXPECT_EQ(run.log[2].robot, 0) << planner;
    EXPECT_EQ(run.log[1].robot, 1) << planner;
    // Robot 1 was given task1 only once robot 0 had arrived at X and planned its way out.
    EXPECT_GE(run.log[1].assigned, finishTime(s, run.log[0]) - 1e-12) << planner;
    EXPECT_GE(run.log[1].assigned, run.log[2].assigned) << planner;
    // And it reaches X after robot 0 has left it.
    const Trajectory& a = run.plan.schedule[0].trajectory;
    EXPECT_GT((a.positionAt(finishTime(s, run.log[1])) - centerOf({6, 0})).norm(), 0.5) << planner;
  }
}

// Found by bench --lifelong (Ma's warehouse, 30 robots, rate 2, seed 2): a robot that delivers
// onto its next task's pickup starts its next leg where another robot's planned disc touched it
// on arrival, so its start's safe interval opened 1e-14 after now and AA-SIPP found nothing.
// The tasks released after the failure (t = 107) are left out: the run to there is the same.
TEST(Lifelong, RobotStartingWhereItWasJustTouchedIsPlanned) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "ma-warehouse-35x21.map");
  Scenario s = generateLifelong(map, "ma-warehouse-35x21.map", 30, 50, 500, 2.0, 2);
  s.tasks.resize(240);
  LifelongOptions o;
  o.planner = "aa-sipp";
  const LifelongRun run = runLifelong(s, o);
  EXPECT_TRUE(run.complete) << run.message;
  EXPECT_EQ(run.metrics.delivered, 240);
  EXPECT_TRUE(validatePlan(s, run.plan).valid());
}

TEST(Lifelong, RunIsDeterministicForASeed) {
  const Scenario s = generateLifelong(smallWarehouse(6), "", 4, 4, 15, 1.0, 7);
  for (const std::string& planner : {std::string("c-repair"), std::string("aa-sipp")}) {
    LifelongOptions o;
    o.planner = planner;
    const LifelongRun a = runLifelong(s, o), b = runLifelong(s, o);
    ASSERT_EQ(a.plan.schedule.size(), b.plan.schedule.size());
    for (std::size_t i = 0; i < a.plan.schedule.size(); ++i) {
      const auto& pa = a.plan.schedule[i].trajectory.points;
      const auto& pb = b.plan.schedule[i].trajectory.points;
      ASSERT_EQ(pa.size(), pb.size()) << planner;
      for (std::size_t k = 0; k < pa.size(); ++k) {
        EXPECT_EQ(pa[k].t, pb[k].t);
        EXPECT_EQ(pa[k].p, pb[k].p);
      }
    }
    for (std::size_t i = 0; i < a.log.size(); ++i) {
      EXPECT_EQ(a.log[i].robot, b.log[i].robot);
      EXPECT_EQ(a.log[i].reached, b.log[i].reached);
    }
  }
  // The generator too: the same seed, the same scenario text.
  std::ostringstream x, y;
  writeScenarioYaml(x, generateLifelong(smallWarehouse(6), "m.map", 4, 4, 15, 1.0, 7));
  writeScenarioYaml(y, generateLifelong(smallWarehouse(6), "m.map", 4, 4, 15, 1.0, 7));
  EXPECT_EQ(x.str(), y.str());
}

TEST(Lifelong, ScenarioWithTasksRoundTrips) {
  TempDir dir;
  Scenario s = generateLifelong(smallWarehouse(5), "", 3, 5, 6, 0.7, 2);
  std::ostringstream text;
  writeScenarioYaml(text, s);
  const Scenario back = parseScenarioYaml(text.str(), dir / "s.yaml");
  ASSERT_TRUE(back.lifelong);
  ASSERT_EQ(back.tasks.size(), s.tasks.size());
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    EXPECT_EQ(back.tasks[i].name, s.tasks[i].name);
    EXPECT_EQ(back.tasks[i].release, s.tasks[i].release);
    EXPECT_EQ(back.tasks[i].errands, s.tasks[i].errands);
  }
  EXPECT_EQ(back.parking, s.parking);
  std::ostringstream again;
  writeScenarioYaml(again, back);
  EXPECT_EQ(again.str(), text.str());
}

TEST(LifelongCli, GeneratedScenarioIsWellFormedAndItsRunValidates) {
  TempDir dir;
  const std::string map = (testing::scenarioDir() / "ma-warehouse-35x21.map").string();
  auto g = runWfsim("generate --map " + map + " --agents 6 --tasks 30 --task-rate 2 --seed 4 -o " +
                    (dir / "s.yaml").string());
  ASSERT_EQ(g.exitCode, 0) << g.out;
  auto c = runWfsim("check-wfi " + (dir / "s.yaml").string());
  EXPECT_EQ(c.exitCode, 0) << c.out;
  EXPECT_NE(c.out.find("well-formed MAPD"), std::string::npos) << c.out;
  auto l = runWfsim("lifelong " + (dir / "s.yaml").string() + " --planner c-repair -o " +
                    (dir / "run.yaml").string());
  ASSERT_EQ(l.exitCode, 0) << l.out;
  EXPECT_NE(l.out.find("30/30 tasks delivered"), std::string::npos) << l.out;
  auto v = runWfsim("validate " + (dir / "s.yaml").string() + " " + (dir / "run.yaml").string());
  EXPECT_EQ(v.exitCode, 0) << v.out;
  const Scenario s = loadScenario(dir / "s.yaml");
  const std::vector<TaskRecord> log = readTaskLog(dir / "run.yaml", s);
  ASSERT_EQ(log.size(), 30u);
  for (const TaskRecord& r : log) EXPECT_TRUE(finished(s, r));
  // render reads the task log from the run file (the pixels are the render suite's).
  auto still = runWfsim("render " + (dir / "s.yaml").string() + " " + (dir / "run.yaml").string() +
                        " --at 20 --size 320x200 -o " + (dir / "still.png").string());
  EXPECT_EQ(still.exitCode, 0) << still.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "still.png"));
}

TEST(LifelongCli, BadInputIsOneLineAndExit2) {
  TempDir dir;
  const std::string head =
      "map: {dimensions: [9, 3]}\nagents:\n  - {name: a, start: [0, 0]}\n  - {name: b, start: "
      "[0, 2]}\n";
  struct Case {
    std::string yaml;
    std::string expect;
    int code;
  };
  const std::vector<Case> cases = {
      {head + "tasks:\n  - {name: t, release: 0, pickup: [9, 0], delivery: [6, 0]}\n",
       "task 't' pickup (9, 0) is out of bounds", 2},
      {"map: {dimensions: [9, 3], obstacles: [[6, 1]]}\nagents:\n  - {start: [0, 0]}\n"
       "tasks:\n  - {name: t, release: 0, pickup: [2, 0], delivery: [6, 1]}\n",
       "task 't' delivery (6, 1) is on a blocked cell", 2},
      {head + "tasks:\n  - {name: t, release: 0, pickup: [0, 2], delivery: [6, 0]}\n",
       "is a parking endpoint", 2},
      {head + "tasks:\n  - {name: t, release: -1, pickup: [2, 0], delivery: [6, 0]}\n",
       "'task 't' release' must not be negative", 2},
      {head + "tasks:\n  - {name: t, release: soon, pickup: [2, 0], delivery: [6, 0]}\n",
       "'task 't' release' is not a number", 2},
      {head + "parking: [[0, 0]]\ntasks: []\n", "fewer than the 2 robots", 2},
      // (4, 1) is the only way past column 4: the endpoint there cuts the corridor.
      {"map: {dimensions: [9, 3], obstacles: [[4, 0], [4, 2]]}\nagents:\n  - {start: [0, 0]}\n"
       "tasks:\n  - {name: t, release: 0, pickup: [4, 1], delivery: [6, 0]}\n",
       "not well-formed MAPD", 1},
  };
  for (const Case& c : cases) {
    writeText(dir / "s.yaml", c.yaml);
    auto r =
        runWfsim("lifelong " + (dir / "s.yaml").string() + " -o " + (dir / "run.yaml").string());
    EXPECT_EQ(r.exitCode, c.code) << c.yaml << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.yaml << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "run.yaml")) << c.yaml;
  }
  auto wfi = runWfsim("check-wfi " + (dir / "s.yaml").string());
  EXPECT_EQ(wfi.exitCode, 1) << wfi.out;
  EXPECT_NE(wfi.out.find("not well-formed MAPD: the parking endpoint (0, 0)"), std::string::npos)
      << wfi.out;
}

}  // namespace
}  // namespace wfsim

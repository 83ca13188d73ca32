// LoRR problems read as they are, lifelong PIBT over them, and the LoRR output JSON.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/yaml_util.hpp"
#include "oracle.hpp"
#include "test_util.hpp"
#include "wfsim/endpoint_map.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/lorr.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;
using testing::TempDir;

std::filesystem::path lorrData() {
  return testing::sourceDir() / "tests" / "data" / "lorr";
}

// ../shared beside the checkout, where every developer and CI has the LoRR problems.
std::filesystem::path shared() {
  return testing::sourceDir().parent_path() / "shared";
}

// The count line of a LoRR list file.
long long countOf(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') return std::stoll(line);
  }
  return -1;
}

Cell cellOfLocation(const GridMap& map, long long location) {
  return {static_cast<int>(location % map.width()), static_cast<int>(location / map.width())};
}

TEST(LorrProblems, EverySharedProblemLoads) {
  const auto root = shared() / "lorr";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << root << " is absent (no ../shared)";
  int problems = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".json" || e.path().filename() == "simulation_time.json") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = loadScenario(e.path());
    ASSERT_TRUE(s.lorr);
    ASSERT_TRUE(s.lifelong);
    const YAML::Node json = YAML::LoadFile(e.path().string());
    EXPECT_EQ(static_cast<int>(s.agents.size()), json["teamSize"].as<int>());
    const auto dir = e.path().parent_path();
    EXPECT_EQ(static_cast<long long>(s.tasks.size()),
              countOf(dir / json["taskFile"].as<std::string>()));
    EXPECT_EQ(s.lorr->numTasksReveal, json["numTasksReveal"].as<double>());
    // The first robot where the agents file's first location says (row * width + col).
    std::ifstream agents(dir / json["agentFile"].as<std::string>());
    std::string line;
    std::vector<long long> values;
    while (std::getline(agents, line)) {
      if (!line.empty() && line[0] != '#') values.push_back(std::stoll(line));
    }
    ASSERT_GE(values.size(), 2u);
    EXPECT_EQ(s.agents[0].start, cellOfLocation(s.map, values[1]));
    for (const Task& t : s.tasks) ASSERT_FALSE(t.errands.empty());
    if (json["version"].as<std::string>() == "2026 LoRR") {
      EXPECT_EQ(s.lorr->edition, 2026);
      EXPECT_EQ(s.lorr->agentCounter, json["agentCounter"].as<int>());
      EXPECT_EQ(s.lorr->agentSize, json["agentSize"].as<double>());
      ASSERT_TRUE(s.lorr->delays);
      EXPECT_EQ(s.lorr->delays->eventModel, json["delayConfig"]["eventModel"].as<std::string>());
      EXPECT_EQ(s.lorr->delays->maxDelay, json["delayConfig"]["maxDelay"].as<int>());
      EXPECT_EQ(s.lorr->delays->pDelay, json["delayConfig"]["pDelay"].as<double>());
    } else {
      EXPECT_EQ(s.lorr->edition, 2024);
    }
    ++problems;
  }
  EXPECT_EQ(problems, 10);
}

// The 2024 main round's WAREHOUSE problem ships in scenarios/lorr (the benchmark's).
TEST(LorrProblems, ShippedWarehouseProblemLoads) {
  const Scenario s =
      loadScenario(testing::scenarioDir() / "lorr" / "warehouse-large-10000" / "WAREHOUSE.json");
  EXPECT_EQ(s.map.width(), 500);
  EXPECT_EQ(s.map.height(), 140);
  EXPECT_EQ(s.agents.size(), 10000u);
  EXPECT_EQ(s.tasks.size(), 100000u);
  ASSERT_TRUE(s.lorr);
  EXPECT_EQ(s.lorr->revealCount(10000), 15000);
  EXPECT_EQ(s.agents[0].start, cellOfLocation(s.map, 54427));
}

TEST(LorrProblems, CellsAreRowTimesWidthPlusColAndTasksKeepTheirErrands) {
  const Scenario s = loadScenario(lorrData() / "small.json");
  ASSERT_EQ(s.map.width(), 12);
  ASSERT_EQ(s.agents.size(), 6u);
  ASSERT_EQ(s.tasks.size(), 40u);
  std::ifstream tasks(lorrData() / "small.tasks");
  std::string line;
  std::getline(tasks, line);  // version
  std::getline(tasks, line);  // count
  for (const Task& t : s.tasks) {
    std::getline(tasks, line);
    std::stringstream items(line);
    std::vector<Cell> expect;
    for (std::string item; std::getline(items, item, ',');) {
      expect.push_back(cellOfLocation(s.map, std::stoll(item)));
    }
    EXPECT_EQ(t.errands, expect) << t.name;
  }
  // E and S are free cells; the robots start facing nowhere in particular (no rotation yet).
  EXPECT_FALSE(s.map.blocked({0, 0}));   // E
  EXPECT_FALSE(s.map.blocked({10, 1}));  // S
  EXPECT_TRUE(s.map.blocked({1, 1}));
  const Scenario s26 = loadScenario(lorrData() / "small-2026.json");
  ASSERT_TRUE(s26.lorr && s26.lorr->delays);
  EXPECT_EQ(s26.lorr->edition, 2026);
  EXPECT_EQ(s26.lorr->delays->seed, 4);
  EXPECT_EQ(s26.lorr->delays->durationModel, "gaussian");
  EXPECT_EQ(s26.lorr->revealCount(6), 9);
}

// Replays a run's motion: every step a unit move or a wait from cell centre to cell centre;
// every logged errand time is when the robot stands on that errand, after its assignment and in
// order; the finished tasks are the count.
void expectReplayMatchesLog(const Scenario& s, const LifelongRun& run, long long steps) {
  ASSERT_EQ(run.plan.schedule.size(), s.agents.size());
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const Trajectory& tr = run.plan.schedule[i].trajectory;
    EXPECT_EQ(tr.endTime(), static_cast<double>(steps));
    Vec2 before = tr.positionAt(0.0);
    EXPECT_EQ(before, centerOf(s.agents[i].start));
    for (long long t = 1; t <= steps; ++t) {
      const Vec2 p = tr.positionAt(static_cast<double>(t));
      EXPECT_EQ(p, p.array().round().matrix()) << s.agents[i].name << " t = " << t;
      EXPECT_LE((p - before).lpNorm<1>(), 1.0 + 1e-12) << s.agents[i].name << " t = " << t;
      EXPECT_FALSE(s.map.blocked({static_cast<int>(p.x()), static_cast<int>(p.y())}));
      before = p;
    }
  }
  long long finishedCount = 0;
  for (std::size_t id = 0; id < run.log.size(); ++id) {
    const TaskRecord& r = run.log[id];
    if (r.robot < 0) {
      EXPECT_TRUE(r.reached.empty());
      continue;
    }
    const Task& task = taskOf(s, r);
    ASSERT_LE(r.reached.size(), task.errands.size());
    EXPECT_GE(r.assigned, r.released);
    double last = r.assigned;
    for (std::size_t k = 0; k < r.reached.size(); ++k) {
      EXPECT_GT(r.reached[k], last) << "task " << id << " errand " << k;
      EXPECT_LE(r.reached[k], static_cast<double>(steps));
      last = r.reached[k];
      const Vec2 p = run.plan.schedule[r.robot].trajectory.positionAt(r.reached[k]);
      EXPECT_EQ(p, centerOf(task.errands[k])) << "task " << id << " errand " << k;
    }
    if (finished(s, r)) ++finishedCount;
  }
  EXPECT_EQ(finishedCount, run.metrics.delivered);
  EXPECT_EQ(run.plan.stats.number("tasks_finished", -1), static_cast<double>(finishedCount));
  EXPECT_EQ(run.metrics.steps, steps);
}

TEST(LifelongPibt, ReplayOfARunMatchesItsTaskLogAndCount) {
  for (const char* problem : {"small.json", "small-2026.json", "small-2023.json"}) {
    SCOPED_TRACE(problem);
    const Scenario s = loadScenario(lorrData() / problem);
    LifelongOptions o;
    o.planner = "pibt";
    o.steps = 80;
    const LifelongRun run = runLifelong(s, o);
    ASSERT_TRUE(run.complete) << run.message;
    EXPECT_GT(run.metrics.delivered, 10);
    expectReplayMatchesLog(s, run, 80);
    EXPECT_EQ(run.radius, kDefaultRadius);
    const ValidationReport v = validatePlan(s, run.plan);
    EXPECT_TRUE(v.valid()) << (v.errors.empty() ? "" : v.errors[0]);
    EXPECT_LE(testing::sampledCheck(s, run.plan, 0.05).worstDepth, 1e-6);
  }
}

// LoRR keeps numTasksReveal x teamSize tasks revealed, in file order, one more as one finishes;
// 2023's round robin gives robot i the lines i, i + teamSize, ...
TEST(LifelongPibt, TasksAreRevealedAndAssignedAsLorrDoes) {
  const Scenario s = loadScenario(lorrData() / "small.json");
  LifelongOptions o;
  o.planner = "pibt";
  o.steps = 80;
  const LifelongRun run = runLifelong(s, o);
  EXPECT_EQ(run.metrics.tasks, 9 + run.metrics.delivered);
  for (std::size_t id = 0; id < run.log.size(); ++id) {
    EXPECT_EQ(run.log[id].task, static_cast<int>(id % s.tasks.size()));
    if (id < 9) {
      EXPECT_EQ(run.log[id].released, 0.0);
    }
  }
  // The k-th task after the first nine is revealed when the k-th task finishes.
  std::vector<double> finishes;
  for (const TaskRecord& r : run.log) {
    if (finished(s, r)) finishes.push_back(r.reached.back());
  }
  std::sort(finishes.begin(), finishes.end());
  for (std::size_t k = 0; k < finishes.size(); ++k) {
    EXPECT_EQ(run.log[9 + k].released, finishes[k]);
  }
  const Scenario s23 = loadScenario(lorrData() / "small-2023.json");
  const LifelongRun r23 = runLifelong(s23, o);
  std::map<int, int> taken;  // robot -> tasks so far
  for (const TaskRecord& r : r23.log) {
    ASSERT_GE(r.robot, 0);
    const int k = taken[r.robot]++;
    EXPECT_EQ(r.task, (r.robot + k * 4) % 20);
  }
}

TEST(LifelongPibt, NoCollisionsOnRandomInstancesByTheSampledOracle) {
  const int instances = testing::sanitized() ? 4 : 12;
  for (int seed = 1; seed <= instances; ++seed) {
    Rng rng(seed);
    const int w = 6 + static_cast<int>(rng.below(8)), h = 5 + static_cast<int>(rng.below(6));
    Scenario s;
    s.map = GridMap(w, h);
    for (int i = 0; i < w * h / 6; ++i) {
      s.map.setBlocked({static_cast<int>(rng.below(w)), static_cast<int>(rng.below(h))}, true);
    }
    std::vector<Cell> free;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (!s.map.blocked({x, y})) free.push_back({x, y});
    rng.shuffle(free);
    const int robots = std::min<int>(2 + static_cast<int>(rng.below(10)), free.size() / 2);
    s.lifelong = true;
    for (int i = 0; i < robots; ++i) {
      s.agents.push_back({"r" + std::to_string(i), free[i], free[i]});
      s.parking.push_back(free[i]);
    }
    for (int k = 0; k < 30; ++k) {
      Task t;
      t.name = "t" + std::to_string(k);
      t.release = rng.uniform() * 20.0;
      const int errands = 1 + static_cast<int>(rng.below(3));
      for (int e = 0; e < errands; ++e) t.errands.push_back(free[rng.below(free.size())]);
      s.tasks.push_back(t);
    }
    LifelongOptions o;
    o.planner = "pibt";
    o.steps = 60;
    o.seed = static_cast<std::uint64_t>(seed);
    const LifelongRun run = runLifelong(s, o);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectReplayMatchesLog(s, run, 60);
    const testing::SampledReport sampled = testing::sampledCheck(s, run.plan, 0.02);
    EXPECT_LE(sampled.worstDepth, 1e-6) << sampled.where;
    const ValidationReport v = validatePlan(s, run.plan);
    EXPECT_TRUE(v.valid()) << (v.errors.empty()
                                   ? (v.conflicts.empty() ? "" : describe(v.conflicts[0], s))
                                   : v.errors[0]);
  }
}

TEST(LifelongPibt, FinishesEveryTaskOfAGeneratedScenarioWithoutAHorizon) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "ma-warehouse-35x21.map");
  const Scenario s = generateLifelong(map, "ma-warehouse-35x21.map", 30, 50, 200, 2.0, 3);
  LifelongOptions o;
  o.planner = "pibt";
  const LifelongRun run = runLifelong(s, o);
  ASSERT_TRUE(run.complete) << run.message;
  EXPECT_EQ(run.metrics.delivered, 200);
  EXPECT_TRUE(validatePlan(s, run.plan).valid());
  // Runs are the same for a seed.
  const LifelongRun again = runLifelong(s, o);
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    ASSERT_EQ(run.plan.schedule[i].trajectory.points.size(),
              again.plan.schedule[i].trajectory.points.size());
  }
}

// Robot a stands in a dead end, its errand outside; robot b stands at the dead end's mouth, its
// errand in the dead end. Should b come first, PIBT alone holds both forever (a cannot step
// aside); with the swap b backs off and a comes out. Every seed orders them one way or the other.
TEST(LifelongPibt, RobotsBlockingEachOtherInADeadEndPass) {
  Scenario s;
  s.map = GridMap(5, 3);
  for (int x : {0, 1, 3, 4}) s.map.setBlocked({x, 0}, true);
  for (int x = 0; x < 5; ++x) s.map.setBlocked({x, 2}, true);
  s.lifelong = true;
  s.agents = {{"a", {2, 0}, {2, 0}}, {"b", {2, 1}, {2, 1}}};
  s.parking = {{2, 0}, {2, 1}};
  s.tasks = {{"out", 0.0, {{0, 1}}}, {"in", 0.0, {{2, 0}}}};
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    LifelongOptions o;
    o.planner = "pibt";
    o.steps = 20;
    o.seed = seed;
    const LifelongRun run = runLifelong(s, o);
    EXPECT_EQ(run.metrics.delivered, 2) << "seed " << seed;
    EXPECT_LE(testing::sampledCheck(s, run.plan, 0.05).worstDepth, 1e-6);
  }
}

// greedy takes the task whose first errand is nearest; lorr (the start kit's default rule) the
// one finished soonest, first errand and the errands after it together.
TEST(LifelongPibt, SchedulersGreedyAndLorrChooseAsTheySay) {
  Scenario s;
  s.map = GridMap(30, 1);
  s.lifelong = true;
  s.agents = {{"r", {10, 0}, {10, 0}}};
  s.parking = {{10, 0}};
  s.tasks = {{"near-long", 0.0, {{11, 0}, {29, 0}}}, {"far-short", 0.0, {{15, 0}, {16, 0}}}};
  for (const char* rule : {"greedy", "lorr"}) {
    LifelongOptions o;
    o.planner = "pibt";
    o.scheduler = rule;
    o.steps = 2;
    const LifelongRun run = runLifelong(s, o);
    const int taken = std::string(rule) == "greedy" ? 0 : 1;
    EXPECT_EQ(run.log[taken].robot, 0) << rule;
    EXPECT_EQ(run.log[taken].assigned, 0.0) << rule;
    EXPECT_EQ(run.log[1 - taken].robot, -1) << rule;
  }
}

TEST(LifelongPibt, RefusesRobotsTooWideForUnitSteps) {
  Scenario s = loadScenario(lorrData() / "small.json");
  s.agents[2].radius = 0.4;
  LifelongOptions o;
  o.planner = "pibt";
  o.steps = 5;
  try {
    runLifelong(s, o);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radii up to sqrt(2)/4"), std::string::npos) << e.what();
  }
}

// The LoRR output of a small run, field by field against PlanViz's reading of it (its
// plan_config.py, action model "MAPF"): starts [row, col, "E"], one comma-separated action string
// per robot whose moves (U: row + 1, D: row - 1, L: col - 1, R: col + 1, W) replay to the run's
// cells, events [t, robot, task, errands done], the schedule and tasks [id, release, [r, c, ...]].
TEST(LorrOutput, MatchesPlanVizSchemaFieldByField) {
  TempDir dir;
  const auto problem = lorrData() / "small.json";
  const auto out = dir / "run.json";
  const auto yaml = dir / "run.yaml";
  const auto l = runWfsim("lifelong " + problem.string() + " --algo pibt --steps 50 -o " +
                          yaml.string() + " --lorr-output " + out.string());
  ASSERT_EQ(l.exitCode, 0) << l.out;
  const Scenario s = loadScenario(problem);
  const std::vector<TaskRecord> log = readTaskLog(yaml, s);
  const Plan plan = readPlanFile(yaml);
  const YAML::Node j = YAML::LoadFile(out.string());
  EXPECT_EQ(j["actionModel"].as<std::string>(), "MAPF");
  EXPECT_EQ(j["version"].as<std::string>(), "2024 LoRR");
  EXPECT_EQ(j["teamSize"].as<int>(), 6);
  EXPECT_EQ(j["makespan"].as<int>(), 50);
  long long finishedCount = 0;
  for (const TaskRecord& r : log) finishedCount += finished(s, r) ? 1 : 0;
  EXPECT_EQ(j["numTaskFinished"].as<long long>(), finishedCount);
  ASSERT_EQ(j["start"].size(), 6u);
  ASSERT_EQ(j["actualPaths"].size(), 6u);
  ASSERT_EQ(j["plannerPaths"].size(), 6u);
  ASSERT_EQ(j["actualSchedule"].size(), 6u);
  for (int i = 0; i < 6; ++i) {
    const YAML::Node start = j["start"][i];
    ASSERT_EQ(start.size(), 3u);
    int row = start[0].as<int>(), col = start[1].as<int>();
    EXPECT_EQ((Cell{col, row}), s.agents[i].start);
    EXPECT_EQ(start[2].as<std::string>(), "E");
    std::stringstream actions(j["actualPaths"][i].as<std::string>());
    int t = 0;
    for (std::string a; std::getline(actions, a, ',');) {
      if (a == "U")
        ++row;
      else if (a == "D")
        --row;
      else if (a == "L")
        --col;
      else if (a == "R")
        ++col;
      else
        EXPECT_EQ(a, "W");
      ++t;
      EXPECT_EQ(centerOf({col, row}), plan.schedule[i].trajectory.positionAt(t)) << i << " " << t;
    }
    EXPECT_EQ(t, 50);
    EXPECT_EQ(j["plannerPaths"][i].as<std::string>(), j["actualPaths"][i].as<std::string>());
  }
  // Events: one per errand reached, at its time; the schedule: "t:task" with t the step after
  // the assignment (when the start kit records it).
  std::map<std::tuple<int, int, int>, int> reachedAt;  // (robot, task, errands done) -> t
  for (std::size_t id = 0; id < log.size(); ++id) {
    for (std::size_t k = 0; k < log[id].reached.size(); ++k) {
      reachedAt[{log[id].robot, static_cast<int>(id), static_cast<int>(k + 1)}] =
          static_cast<int>(log[id].reached[k]);
    }
  }
  std::size_t events = 0;
  for (const YAML::Node& e : j["events"]) {
    ASSERT_EQ(e.size(), 4u);
    const auto key = std::make_tuple(e[1].as<int>(), e[2].as<int>(), e[3].as<int>());
    ASSERT_TRUE(reachedAt.count(key));
    EXPECT_EQ(e[0].as<int>(), reachedAt[key]);
    ++events;
  }
  EXPECT_EQ(events, reachedAt.size());
  for (int i = 0; i < 6; ++i) {
    std::stringstream items(j["actualSchedule"][i].as<std::string>());
    for (std::string item; std::getline(items, item, ',');) {
      const int t = std::stoi(item.substr(0, item.find(':')));
      const int id = std::stoi(item.substr(item.find(':') + 1));
      ASSERT_LT(id, static_cast<int>(log.size()));
      EXPECT_EQ(log[id].robot, i);
      EXPECT_EQ(t, static_cast<int>(log[id].assigned) + 1);
    }
  }
  ASSERT_EQ(j["tasks"].size(), log.size());
  for (std::size_t id = 0; id < log.size(); ++id) {
    const YAML::Node t = j["tasks"][id];
    EXPECT_EQ(t[0].as<std::size_t>(), id);
    EXPECT_EQ(t[1].as<double>(), log[id].released);
    const Task& task = taskOf(s, log[id]);
    ASSERT_EQ(t[2].size(), 2 * task.errands.size());
    for (std::size_t k = 0; k < task.errands.size(); ++k) {
      EXPECT_EQ(t[2][2 * k].as<int>(), task.errands[k].y);
      EXPECT_EQ(t[2][2 * k + 1].as<int>(), task.errands[k].x);
    }
  }
  EXPECT_EQ(j["plannerTimes"].size(), 50u);
  EXPECT_EQ(j["errors"].size(), 0u);
}

// A LoRR problem through the commands: lifelong writes the compact run file, which validate,
// render and view read with the problem; the time limit stops a run with exit 4.
TEST(LifelongCli, LorrRunIsReadBackByValidateRenderAndView) {
  TempDir dir;
  const std::string problem = (lorrData() / "small.json").string();
  const std::string run = (dir / "run.yaml").string();
  const auto l = runWfsim("lifelong " + problem + " --algo pibt --steps 40 -o " + run);
  ASSERT_EQ(l.exitCode, 0) << l.out;
  EXPECT_NE(l.out.find("40 steps, tasks_finished "), std::string::npos) << l.out;
  std::ifstream in(run);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(": \"steps of 1 from "), std::string::npos);
  const auto v = runWfsim("validate " + problem + " " + run);
  EXPECT_EQ(v.exitCode, 0) << v.out;
  EXPECT_NE(v.out.find("valid: 6 agents, 0 errors, 0 conflicts"), std::string::npos) << v.out;
  const auto r = runWfsim("render " + problem + " " + run + " --at 12 --size 240x160 -o " +
                          (dir / "still.png").string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  const auto w = runWfsim("view " + problem + " " + run + " -o " + (dir / "run.html").string());
  EXPECT_EQ(w.exitCode, 0) << w.out;
  const auto t = runWfsim("lifelong " + problem + " --algo pibt --steps 1000000 --time-limit " +
                          "0.05 -o " + (dir / "cut.yaml").string());
  EXPECT_EQ(t.exitCode, 4) << t.out;
  EXPECT_NE(t.out.find("the time limit of 0.05"), std::string::npos) << t.out;
}

// Token Passing within a horizon: the run stops at time N, its plan valid, every logged time by N.
TEST(LifelongCli, TokenPassingStopsAtTheHorizon) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "ma-warehouse-35x21.map");
  const Scenario s = generateLifelong(map, "ma-warehouse-35x21.map", 10, 20, 200, 2.0, 5);
  for (const char* planner : {"c-repair", "c-sipp"}) {
    LifelongOptions o;
    o.planner = planner;
    o.steps = 120;
    const LifelongRun run = runLifelong(s, o);
    ASSERT_TRUE(run.complete) << run.message;
    EXPECT_GT(run.metrics.delivered, 5) << planner;
    EXPECT_LT(run.metrics.delivered, 200) << planner;
    long long finishedCount = 0;
    for (const TaskRecord& r : run.log) {
      for (double t : r.reached) EXPECT_LE(t, 120.0) << planner;
      if (r.robot >= 0) {
        EXPECT_LE(r.assigned, 120.0) << planner;
      }
      finishedCount += finished(s, r) ? 1 : 0;
    }
    EXPECT_EQ(finishedCount, run.metrics.delivered);
    for (const AgentPlan& a : run.plan.schedule) EXPECT_LE(a.trajectory.endTime(), 120.0);
    EXPECT_TRUE(validatePlan(s, run.plan).valid()) << planner;
  }
}

TEST(LifelongMaps, Pibt2AndKivaMapsGiveTheirEndpoints) {
  const auto root = shared() / "lifelong-maps";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << root << " is absent (no ../shared)";
  const std::optional<EndpointMap> pd = loadEndpointMap(root / "pibt2-warehouse.map.pd");
  ASSERT_TRUE(pd);
  EXPECT_EQ(pd->map.width(), 35);
  EXPECT_EQ(pd->map.height(), 21);
  EXPECT_EQ(pd->parking.size(), 50u);
  EXPECT_EQ(pd->taskEndpoints.size(), 302u);
  const std::optional<EndpointMap> kiva = loadEndpointMap(root / "rhcr-kiva.map");
  ASSERT_TRUE(kiva);
  EXPECT_EQ(kiva->map.width(), 46);
  EXPECT_EQ(kiva->map.height(), 33);
  EXPECT_EQ(kiva->parking.size(), 192u);
  EXPECT_EQ(kiva->taskEndpoints.size(), 480u);
  EXPECT_FALSE(loadEndpointMap(testing::scenarioDir() / "ma-warehouse-35x21.map"));
  const Scenario s = generateLifelong(*kiva, "", 40, 0, 50, 1.0, 2);
  EXPECT_TRUE(checkWellFormed(s).wellFormed) << checkWellFormed(s).problem;
  LifelongOptions o;
  o.planner = "c-repair";
  EXPECT_TRUE(runLifelong(s, o).complete);
}

// The generator's rule holds on the MovingAI warehouses, whose walls ring the map.
TEST(LifelongMaps, GenerateTasksOnTheMovingAiWarehouses) {
  for (const char* name : {"warehouse-10-20-10-2-1.map", "warehouse-20-40-10-2-2.map"}) {
    const GridMap map = loadMovingAiMap(testing::scenarioDir() / name);
    const Scenario s = generateLifelong(map, name, 500, 0, 20, 1.0, 1);
    EXPECT_EQ(s.parking.size(), 500u) << name;
    const WellFormedReport r = checkWellFormed(s);
    EXPECT_TRUE(r.wellFormed) << name << ": " << r.problem;
  }
}

}  // namespace
}  // namespace wfsim

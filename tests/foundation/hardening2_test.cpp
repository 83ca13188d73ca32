// Reproductions of issue 32's defects that need more than one command line (the one-line ones
// are rows of tests/data/bad/cases.tsv; the outputs are output_policy_test.cpp, the shard records
// tests/bench/).

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "run_planner.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = testing::sourceDir() / "tests" / "data" / "bad";

// What `wfsim lifelong` prints of a run: "service time mean X".
double serviceMean(const std::string& out) {
  const std::size_t at = out.find("service time mean ");
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 18));
}

std::string lifelongScenario(const std::string& release) {
  return "map: {dimensions: [7, 5], obstacles: [[3, 2]]}\n"
         "agents:\n  - {name: a, start: [0, 0]}\n  - {name: b, start: [0, 4]}\n"
         "tasks:\n  - {name: t0, release: " +
         release + ", pickup: [2, 2], delivery: [4, 2]}\n";
}

// Defect 2: a task released late in the model's time range is served as one released at 0 (the
// same service time, a run its own validate accepts); beyond the range it is refused when read,
// naming the field, as every time of a plan is.
TEST(Hardening2, TimesKeepTheirResolutionOrAreRefused) {
  testing::TempDir dir;
  testing::writeText(dir / "early.yaml", lifelongScenario("0"));
  testing::writeText(dir / "late.yaml", lifelongScenario("999999000"));
  const auto early =
      testing::runWfsim("lifelong early.yaml -o early-run.yaml", dir.path().string());
  const auto late = testing::runWfsim("lifelong late.yaml -o late-run.yaml", dir.path().string());
  ASSERT_EQ(early.exitCode, 0) << early.out;
  ASSERT_EQ(late.exitCode, 0) << late.out;
  EXPECT_NE(late.out.find("1/1 tasks delivered"), std::string::npos) << late.out;
  EXPECT_GT(serviceMean(early.out), 5.0) << early.out;
  EXPECT_NEAR(serviceMean(late.out), serviceMean(early.out), 1e-6) << late.out;
  const auto valid = testing::runWfsim("validate late.yaml late-run.yaml", dir.path().string());
  EXPECT_EQ(valid.exitCode, 0) << valid.out;

  // Released at 1e9, the task is delivered beyond the range: the run is refused, not claimed.
  testing::writeText(dir / "edge.yaml", lifelongScenario("1e9"));
  const auto edge = testing::runWfsim("lifelong edge.yaml", dir.path().string());
  EXPECT_EQ(edge.exitCode, 2) << edge.out;
  EXPECT_NE(edge.out.find("': t = 100000000"), std::string::npos) << edge.out;
  EXPECT_NE(edge.out.find(" is beyond the model's time range (at most 1e9)"), std::string::npos)
      << edge.out;
  EXPECT_EQ(std::count(edge.out.begin(), edge.out.end(), '\n'), 1) << edge.out;
  for (const char* release : {"1.000001e9", "4.5e15", "1e16"}) {
    testing::writeText(dir / "beyond.yaml", lifelongScenario(release));
    const auto r = testing::runWfsim("lifelong beyond.yaml", dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << release << ": " << r.out;
    EXPECT_NE(r.out.find("beyond.yaml:6: 'task 't0' release' = "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("is beyond the model's time range (at most 1e9)"), std::string::npos)
        << r.out;
  }

  // A plan's times: in the writers' form (the line reader) and in any other (yaml-cpp), the same
  // message; 1e9 itself is in the range.
  const std::string head = "schedule:\n  agent0:\n    - {x: 0, y: 0, t: 0}\n";
  EXPECT_NO_THROW(parsePlanYaml(head + "    - {x: 0, y: 0, t: 1000000000}\n", "p.yaml"));
  for (const char* line :
       {"    - {x: 0, y: 0, t: 1000000001}\n", "    - {t: 1000000001, x: 0, y: 0}\n",
        "    - {x: 0, y: 0, t: -1.0e10}\n"}) {
    try {
      parsePlanYaml(head + line, "p.yaml");
      ADD_FAILURE() << line << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("p.yaml:4: 't' = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("beyond the model's time range"), std::string::npos)
          << e.what();
    }
  }
  // No plan beyond the range is written (it could not be read back).
  Plan p;
  p.schedule.push_back({"agent0", {}, {}});
  p.schedule[0].trajectory.points = {{0, Vec2(0, 0)}, {2e9, Vec2(0, 0)}};
  std::ostringstream text;
  EXPECT_THROW(writePlanYaml(text, p), InputError);
}

// One agent on the empty 12x4 map moving along y = 0 at its speed 1, waypoints `points`.
ValidationReport validateMoves(const std::vector<Waypoint>& points, double goalX) {
  Scenario s;
  s.map = GridMap(12, 4);
  s.agents.push_back({"agent0", {0, 0}, {static_cast<int>(goalX), 0}});
  Plan p;
  p.schedule.push_back({"agent0", {points}, {}});
  return validatePlan(s, p);
}

// Defect 4: the speed limit has the tolerance of positions and contacts (1e-6): a waypoint off by
// a rounding passes, one off by more does not, and many small excesses do not add up to a jump.
TEST(Hardening2, SpeedHasTheToleranceOfPositions) {
  const auto moved = [](double by) {
    return validateMoves({{0, Vec2(0, 0)}, {1, Vec2(1 + by, 0)}, {11 + by, Vec2(11, 0)}}, 11);
  };
  EXPECT_TRUE(moved(1e-7).valid()) << moved(1e-7).errors.front();  // needs speed 1.0000001
  EXPECT_TRUE(moved(9e-7).valid());
  const ValidationReport far = moved(2e-6);
  ASSERT_EQ(far.errors.size(), 1u);
  EXPECT_NE(far.errors[0].find("waypoint 1 at t = 1 needs speed 1, above 1"), std::string::npos)
      << far.errors[0];

  // Every waypoint of a walk at full speed off by up to 4e-7 (rounding by another tool): valid.
  Rng rng(32);
  std::vector<Waypoint> noisy;
  for (int k = 0; k <= 11; ++k) {
    const double off = k == 0 || k == 11 ? 0.0 : rng.uniform(-4e-7, 4e-7);
    noisy.push_back({static_cast<double>(k), Vec2(k + off, 0)});
  }
  const ValidationReport walk = validateMoves(noisy, 11);
  EXPECT_TRUE(walk.valid()) << (walk.errors.empty() ? "" : walk.errors.front());

  // A jump of 1e-3 made of a thousand steps of 1e-6 at one instant: refused.
  std::vector<Waypoint> steps = {{0, Vec2(0, 0)}};
  for (int k = 1; k <= 1000; ++k) steps.push_back({0, Vec2(k * 1e-6, 0)});
  steps.push_back({11, Vec2(11, 0)});
  const ValidationReport jump = validateMoves(steps, 11);
  ASSERT_FALSE(jump.errors.empty());
  EXPECT_NE(jump.errors[0].find("needs speed inf, above 1"), std::string::npos) << jump.errors[0];
}

// Defect 3: names longer than YAML allows a simple key (1024 characters) read back from every
// file that carries them: plans, simulation results, lifelong runs and their task logs.
TEST(Hardening2, LongNamesReadBackFromEveryFile) {
  testing::TempDir dir;
  fs::copy(kCorpus / "ok.map", dir / "ok.map");
  const std::string longName(1025, 'r');
  const std::string escaped = "\\u0001" + std::string(200, 'e') + "\\u2028";  // escapes in YAML
  testing::writeText(dir / "s.yaml", "map: ok.map\nagents:\n  - {name: " + longName +
                                         ", start: [0, 0], goal: [3, 2]}\n  - {name: \"" +
                                         std::string(900, '\'') + escaped +
                                         "\", start: [3, 0], goal: [0, 2]}\n");
  const auto run = [&](const std::string& args) {
    const auto r = testing::runWfsim(args, dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.out.substr(0, 2000);
  };
  for (const char* algo : {"c-repair", "aa-repair", "c-sipp", "ecbs", "lacam", "naive"}) {
    run("plan s.yaml --algo " + std::string(algo) + " -o p.yaml");
    run("validate s.yaml p.yaml");
  }
  run("simulate s.yaml p.yaml --execution ordered -o r.yaml --executed-plan e.yaml");
  run("validate s.yaml e.yaml");
  run("view s.yaml p.yaml --sim r.yaml -o v.html");
  run("render s.yaml p.yaml --sim r.yaml --at 1 --size 64x48 -o still.png");

  testing::writeText(
      dir / "l.yaml",
      "map: {dimensions: [7, 5], obstacles: [[3, 2]]}\nagents:\n  - {name: " + longName +
          ", start: [0, 0]}\n  - {name: b, start: [0, 4]}\ntasks:\n  - " +
          "{name: " + std::string(1100, 't') + ", release: 0, pickup: [2, 2], delivery: [4, 2]}\n");
  run("lifelong l.yaml -o run.yaml");
  run("validate l.yaml run.yaml");
  run("render l.yaml run.yaml --at 2 --size 64x48 -o lifelong.png");  // reads the task log
}

// Defect 6: a robot whose start is its goal is already there: the scenario is well-formed (the
// endpoints must differ across robots, not within one), and every planner plans it.
TEST(Hardening2, RobotAtItsGoalIsWellFormed) {
  const Scenario s = loadScenario(kCorpus / "self-goal.yaml");
  const WellFormedReport r = checkWellFormed(s);
  EXPECT_TRUE(r.wellFormed) << r.problem;
  for (const std::string& algo : plannerNames()) {
    const Evaluation run = testing::runAlgo(algo, s);
    ASSERT_TRUE(run.status.solved()) << algo << ": " << run.status.message;
    const ValidationReport v = validatePlan(s, run.plan);
    EXPECT_TRUE(v.valid()) << algo << ": " << (v.errors.empty() ? "conflict" : v.errors.front());
  }
  // Another robot's start as a goal is still refused.
  EXPECT_FALSE(checkWellFormed(loadScenario(kCorpus / "swap-ends.yaml")).wellFormed);
}

}  // namespace
}  // namespace wfsim

// Reproductions of issue 17's defects that need more than one command line (the one-line ones are
// rows of tests/data/bad/cases.tsv), and the write-read round trip as a property test.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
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

const std::filesystem::path kBad = testing::sourceDir() / "tests" / "data" / "bad";

Scenario twoOnOpenMap() {
  return loadScenario(kBad / "resting.yaml");
}

// The plan of plan-collide-late.yaml: agent0 rests at (2, 1) from t = 2, agent1 waits until `late`
// and then walks through (2, 1). (Since issue 32 the reader refuses the file's times, beyond the
// model's range; the validator itself still handles them.)
Plan collideLate(double late) {
  Plan p;
  p.schedule.resize(2);
  p.schedule[0].name = "agent0";
  p.schedule[0].trajectory.points = {{0, Vec2(0, 1)}, {2, Vec2(2, 1)}};
  p.schedule[1].name = "agent1";
  p.schedule[1].trajectory.points = {
      {0, Vec2(2, 0)}, {late, Vec2(2, 0)}, {late + 4096, Vec2(2, 2)}};
  return p;
}

// Defect 1: a waypoint time near 1e19 overflowed the time slot and dropped the pair test.
TEST(Hardening, ValidatorFindsACollisionAtHugeTimes) {
  const Scenario s = twoOnOpenMap();
  EXPECT_THROW(readPlanFile(kBad / "plan-collide-late.yaml"), InputError);
  const ValidationReport r = validatePlan(s, collideLate(1e19));
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_EQ(r.conflicts[0].b, 1);
  EXPECT_GT(r.conflicts[0].t, 9e18);
}

// Defect 1: resting costs O(1): rests until 1e12 and 1e300 validate at once, and a collision after
// such a rest is still found.
TEST(Hardening, ValidatorRestIsConstantWork) {
  const Scenario s = twoOnOpenMap();
  for (double rest : {1e7, 1e12, 1e100, 1e300}) {
    // One time unit per cell, or more where a unit is below the rounding of `rest`.
    const double d = std::max(1.0, rest * 1e-14);
    Plan p;
    p.schedule.resize(2);
    p.schedule[0].name = "agent0";
    p.schedule[0].trajectory.points = {
        {0, Vec2(0, 1)}, {1, Vec2(1, 1)}, {2, Vec2(1, 2)}, {3, Vec2(2, 2)}, {4, Vec2(2, 1)}};
    p.schedule[1].name = "agent1";
    p.schedule[1].trajectory.points = {{0, Vec2(2, 0)},
                                       {rest, Vec2(2, 0)},
                                       {rest + d, Vec2(3, 0)},
                                       {rest + 3 * d, Vec2(3, 2)},
                                       {rest + 4 * d, Vec2(2, 2)}};
    const ValidationReport r = validatePlan(s, p);
    EXPECT_TRUE(r.valid()) << rest << (r.errors.empty() ? "" : ": " + r.errors[0]);
    // agent0 parks at (3, 1) instead, on agent1's path after the rest.
    p.schedule[0].trajectory.points = {
        {0, Vec2(0, 1)}, {1, Vec2(1, 1)}, {2, Vec2(2, 1)}, {3, Vec2(3, 1)}};
    const ValidationReport hit = validatePlan(s, p);
    ASSERT_EQ(hit.conflicts.size(), 1u) << rest;
    EXPECT_GE(hit.conflicts[0].t, rest);
  }
}

// Defect 1: a very slow agent is refused by the reader rather than hanging the validator; the
// slowest accepted speed validates at once.
TEST(Hardening, SlowestSpeedValidatesAtOnce) {
  EXPECT_THROW(loadScenario(kBad / "speed-tiny.yaml"), InputError);
  Scenario s = twoOnOpenMap();
  for (Agent& a : s.agents) a.speed = kMinSpeed;
  Plan p;
  for (const Agent& a : s.agents) {
    AgentPlan ap;
    ap.name = a.name;
    ap.trajectory.points = {{0, centerOf(a.start)}};
    p.schedule.push_back(ap);
  }
  p.schedule[0].trajectory.points.push_back({2e6, Vec2(2, 1)});
  p.schedule[1].trajectory.points.push_back({3e6, Vec2(3, 0)});
  p.schedule[1].trajectory.points.push_back({5e6, Vec2(3, 2)});
  p.schedule[1].trajectory.points.push_back({6e6, Vec2(2, 2)});
  const ValidationReport r = validatePlan(s, p);
  EXPECT_TRUE(r.valid()) << (r.errors.empty() ? "" : r.errors[0]);
}

// Defect 1: a waypoint far off the map is an error, not a walk over 1e300 cells.
TEST(Hardening, WaypointFarOffTheMapIsAnError) {
  const Scenario s = twoOnOpenMap();
  Plan p = collideLate(1e3);
  p.schedule[1].trajectory.points[2].p = Vec2(1e300, 0);
  const ValidationReport r = validatePlan(s, p);
  ASSERT_FALSE(r.errors.empty());
  bool named = false;
  for (const std::string& e : r.errors) named |= e.find("leaves the map") != std::string::npos;
  EXPECT_TRUE(named);
}

// Defect 2: the cell count is bounded before anything is allocated.
TEST(Hardening, MapCellCountIsBounded) {
  EXPECT_THROW(GridMap(65536, 65537), InputError);
  std::istringstream header("type octile\nheight 100000\nwidth 100000\nmap\n");
  EXPECT_THROW(parseMovingAiMap(header, "h.map"), InputError);
  const GridMap ok(10000, 10000);
  EXPECT_EQ(ok.index({9999, 9999}), 99999999);
}

// Defect 6: whatever the readers accept, the writers write back unchanged: names and numbers
// drawn at random, scenario and plan written, read and compared.
TEST(Hardening, ScenarioAndPlanRoundTripAnyNameAndNumber) {
  const std::vector<std::string> pieces = {
      "a", "Z", "0", "-", " ", "?", "~", ":", "#", "\r", "\t", "\"", "\\", "\n", "'", "null",
      "Null", "true", "no", "- x", "? y", "{", "[", "&", "*", "!", "%", "@", "`", ",", "é",
      "\xe2\x80\xa8", "\xef\xbb\xbf", "\xc2\x85", "1e3", ".inf",
      // Issue 32: keys past YAML's 1024-character limit
      // for a simple key, plain and escaped.
      std::string(1030, 'n'), std::string(180, '\x01'), std::string(100, '"')};
  Rng rng(17);
  for (int round = 0; round < 300; ++round) {
    Scenario s;
    s.map = GridMap(12, 4);
    const int n = static_cast<int>(rng.below(5));
    for (int i = 0; i < n; ++i) {
      Agent a;
      const int len = 1 + static_cast<int>(rng.below(4));
      for (int k = 0; k < len; ++k) a.name += pieces[rng.below(pieces.size())];
      a.name += std::to_string(i);  // distinct
      a.start = {3 * i, 0};
      a.goal = {3 * i, 3};
      a.radius = rng.uniform(0.05, 0.5);
      a.speed = std::exp(rng.uniform(std::log(kMinSpeed), std::log(kMaxSpeed)));
      s.agents.push_back(a);
    }
    std::ostringstream text;
    writeScenarioYaml(text, s);
    const Scenario back = parseScenarioYaml(text.str(), "round.yaml");
    ASSERT_EQ(back.agents.size(), s.agents.size()) << text.str();
    Plan plan;
    plan.stats.set("algorithm", s.agents.empty() ? std::string("1") : s.agents[0].name);
    plan.stats.set("ratio", rng.uniform(-1e300, 1e300));
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      EXPECT_EQ(back.agents[i].name, s.agents[i].name) << text.str();
      EXPECT_EQ(back.agents[i].start, s.agents[i].start);
      EXPECT_EQ(back.agents[i].goal, s.agents[i].goal);
      EXPECT_EQ(back.agents[i].radius, s.agents[i].radius);
      EXPECT_EQ(back.agents[i].speed, s.agents[i].speed);
      AgentPlan ap;
      ap.name = s.agents[i].name;
      ap.trajectory.points = {{0, centerOf(s.agents[i].start)},
                              {rng.uniform(0, kMaxTime), centerOf(s.agents[i].goal)}};
      ap.stats.set("waits", static_cast<long long>(rng.below(1000)));
      plan.schedule.push_back(ap);
    }
    std::ostringstream planText;
    writePlanYaml(planText, plan);
    const Plan planBack = parsePlanYaml(planText.str(), "round-plan.yaml");
    ASSERT_EQ(planBack.schedule.size(), plan.schedule.size()) << planText.str();
    EXPECT_EQ(std::get<std::string>(*planBack.stats.find("algorithm")),
              std::get<std::string>(*plan.stats.find("algorithm")));
    EXPECT_EQ(planBack.stats.number("ratio"), plan.stats.number("ratio"));
    for (std::size_t i = 0; i < plan.schedule.size(); ++i) {
      EXPECT_EQ(planBack.schedule[i].name, plan.schedule[i].name) << planText.str();
      EXPECT_EQ(planBack.schedule[i].trajectory.points[1].t,
                plan.schedule[i].trajectory.points[1].t);
      EXPECT_EQ(planBack.schedule[i].stats.number("waits"), plan.schedule[i].stats.number("waits"));
    }
  }
}

// Defect 6 end to end: plan writes what its own validate accepts, for awkward names and for no
// agents at all.
TEST(Hardening, PlanOfAwkwardNamesValidates) {
  testing::TempDir dir;
  std::filesystem::copy(kBad / "open.map", dir / "open.map");
  testing::writeText(dir / "names.yaml",
                     "map: open.map\nagents:\n"
                     "  - {name: \"- x\", start: [0, 0], goal: [0, 2]}\n"
                     "  - {name: \"? y\", start: [1, 0], goal: [1, 2]}\n"
                     "  - {name: \"~\", start: [2, 0], goal: [2, 2]}\n"
                     "  - {name: \"Null\", start: [3, 0], goal: [3, 2]}\n"
                     "  - {name: \"cr\\r\", start: [4, 0], goal: [4, 2]}\n");
  testing::writeText(
      dir / "tab.yaml",
      "map: open.map\nagents:\n  - {name: \"tab\\t\", start: [0, 0], goal: [4, 2]}\n");
  testing::writeText(dir / "none.yaml", "map: open.map\nagents: []\n");
  for (const char* scenario : {"names.yaml", "tab.yaml", "none.yaml"}) {
    for (const char* algo : {"c-repair", "aa-repair", "c-sipp", "ecbs", "naive"}) {
      const std::string p = (dir / (std::string(algo) + "-" + scenario)).string();
      const auto planned = testing::runWfsim(
          "plan " + std::string(scenario) + " --algo " + algo + " -o " + p, dir.path().string());
      ASSERT_EQ(planned.exitCode, 0) << scenario << " " << algo << "\n" << planned.out;
      const auto checked =
          testing::runWfsim("validate " + std::string(scenario) + " " + p, dir.path().string());
      EXPECT_EQ(checked.exitCode, 0) << scenario << " " << algo << "\n"
                                     << checked.out << testing::readText(p);
    }
  }
}

// Defect 7: a planner that runs out of time returns at once, lower bounds and all. 10,000 agents
// took 26 s with --time-limit 0.5; the bound here is loose for a busy machine.
TEST(Hardening, TimeLimitHoldsOnALargeInstance) {
  // Starts in the top rows, goals in the bottom ones, two cells apart: built at once.
  const int side = 300;
  const int agents = testing::sanitized() ? 2000 : 6000;
  Scenario s;
  s.map = GridMap(side, side);
  for (int i = 0; i < agents; ++i) {
    const int x = 2 * (i % (side / 2)), row = 2 * (i / (side / 2));
    s.agents.push_back({"agent" + std::to_string(i), {x, row}, {x, side - 1 - row}});
  }
  for (const char* algo : {"c-repair", "aa-repair", "c-sipp", "ecbs", "naive"}) {
    const auto start = std::chrono::steady_clock::now();
    const Evaluation run = testing::runAlgo(algo, s, {}, 1, 0.2);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (run.status.solved()) continue;  // solved within the limit is fine too
    // ECBS's tables for 6000 agents may pass its memory limit first.
    EXPECT_TRUE(run.status.kind == StatusKind::kTimeLimit ||
                run.status.kind == StatusKind::kMemoryLimit)
        << algo << ": " << run.status.message;
    EXPECT_LT(took, 2.0) << algo;
  }
}

// Defect 8: ECBS refuses more memory than its limit, as its own failure.
TEST(Hardening, EcbsMemoryLimitIsItsOwnFailure) {
  const Scenario s = generateWellFormed(GridMap(64, 64), "", 100, 1, Layout::kRandom);
  // 100 distance tables of 4096 cells need 1.6 MiB.
  const Evaluation run = testing::runAlgo("ecbs", s, {{"memory_limit", "1"}});
  EXPECT_EQ(run.status.kind, StatusKind::kMemoryLimit) << run.status.message;
  EXPECT_TRUE(std::get<bool>(*run.plan.stats.find("memory_limit_hit")));
  EXPECT_FALSE(std::get<bool>(*run.plan.stats.find("time_limit_hit")));
}

// Defect 8: plan has a finite default time limit, stated in --help; 0 and inf mean none.
TEST(Hardening, PlanHelpStatesTheDefaults) {
  const auto help = testing::runWfsim("plan --help");
  EXPECT_NE(help.out.find("--time-limit"), std::string::npos);
  EXPECT_NE(help.out.find("=60"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("=aa-repair"), std::string::npos) << help.out;
  const auto sim = testing::runWfsim("simulate --help");
  for (const char* d : {"=240", "=detect", "=0.0001", "repeatable"})
    EXPECT_NE(sim.out.find(d), std::string::npos) << d << "\n" << sim.out;
  for (const char* limit : {"0", "inf"}) {
    const auto r =
        testing::runWfsim("plan good.yaml --time-limit " + std::string(limit), kBad.string());
    EXPECT_EQ(r.exitCode, 0) << limit << "\n" << r.out;
  }
}

// Defect 4: radii beyond a planner's model are refused by that planner.
TEST(Hardening, PlannersRefuseRadiiTheyCannotHandle) {
  Scenario s = loadScenario(kBad / "good.yaml");
  for (Agent& a : s.agents) a.radius = 0.45;
  EXPECT_EQ(testing::runAlgo("ecbs", s).status.kind, StatusKind::kNotApplicable);
  EXPECT_EQ(testing::runAlgo("c-repair", s).status.kind, StatusKind::kSolved);
  for (Agent& a : s.agents) a.radius = 0.6;
  for (const std::string& name : plannerNames()) {
    const Evaluation run = testing::runAlgo(name, s);
    EXPECT_EQ(run.status.kind, StatusKind::kNotApplicable) << name;
    EXPECT_NE(run.status.message.find("agent '"), std::string::npos) << run.status.message;
  }
}

// Defect 12: the error for a file that is not a map names the path and nothing of its content.
TEST(Hardening, ForeignFileIsNotEchoed) {
  const auto r = testing::runWfsim("check-wfi map-passwd.yaml", kBad.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out.find("root"), std::string::npos) << r.out;
}

// The command line: a plan made from a .scen's first rows is validated, simulated and rendered
// against the same rows without --agents, and --map replaces the .scen's map column.
TEST(Hardening, ScenRowsAndMapOverrideCarryOver) {
  testing::TempDir dir;
  const std::string scen = (kBad / "no-map-beside.scen").string();
  const std::string map = (kBad / "open.map").string();
  const std::string plan = (dir / "p.yaml").string();
  auto r = testing::runWfsim("plan " + scen + " --map " + map + " --agents 1 -o " + plan);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("validate " + scen + " " + plan + " --map " + map);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("valid: 1 agents"), std::string::npos) << r.out;
  r = testing::runWfsim("simulate " + scen + " " + plan + " --map " + map);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("check-wfi " + scen + " --map " + map + " --agents 1");
  EXPECT_EQ(r.exitCode, 0) << r.out;
}

// A plan records its scenario and how many of its agents: validate, simulate and render of a
// .scen's first rows need no --agents, and one that contradicts the record is refused (exit 2).
TEST(Hardening, PlanRecordsItsSourceRows) {
  testing::TempDir dir;
  const std::string map = (testing::sourceDir() / "scenarios" / "warehouse-70x46.map").string();
  auto r = testing::runWfsim("generate --map " + map + " --agents 12 --seed 5 -o " +
                             (dir / "s.yaml").string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Scenario s = loadScenario(dir / "s.yaml");
  {
    std::ofstream scen(dir / "s.scen");
    scen << "version 1\n";
    for (const Agent& a : s.agents) {
      scen << "0\t" << map << "\t70\t46\t" << a.start.x << "\t" << a.start.y << "\t" << a.goal.x
           << "\t" << a.goal.y << "\t1\n";
    }
  }
  const std::string files = (dir / "s.scen").string() + " " + (dir / "p.yaml").string();
  r = testing::runWfsim("plan " + (dir / "s.scen").string() + " --agents 10 --algo c-repair -o " +
                        (dir / "p.yaml").string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(readPlanFile(dir / "p.yaml").source.agents, 10);
  r = testing::runWfsim("validate " + files);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("valid: 10 agents"), std::string::npos) << r.out;
  r = testing::runWfsim("simulate " + files + " --execution ordered --executed-plan " +
                        (dir / "e.yaml").string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("render " + files + " --at 5 --size 160x90 -o " +
                        (dir / "still.png").string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  // The executed plan records the same rows.
  r = testing::runWfsim("validate " + (dir / "s.scen").string() + " " + (dir / "e.yaml").string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("validate " + files + " --agents 12");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("p.yaml: source.agents records 10 agents, but --agents asks for 12"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  // A plan file from before the record keeps working.
  Plan old = readPlanFile(dir / "p.yaml");
  old.source = {};
  writePlanFile(dir / "p.yaml", old);
  r = testing::runWfsim("validate " + files);
  EXPECT_EQ(r.exitCode, 0) << r.out;
}

}  // namespace
}  // namespace wfsim

namespace wfsim {
namespace {

int temporariesOf(const std::filesystem::path& dir, const std::string& name) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    n += f.rfind("." + name + ".", 0) == 0 ? 1 : 0;
  }
  return n;
}

// Defect 11: an interrupted render leaves no hidden partial video, and a stale one from a killed
// run is removed by the next run of the same output.
TEST(Hardening, InterruptedRenderLeavesNoTemporary) {
  if (testing::runCommand("command -v ffmpeg").exitCode != 0) GTEST_SKIP() << "ffmpeg is missing";
  testing::TempDir dir;
  for (const char* f : {"good.yaml", "ok.map", "plan-good.yaml"})
    std::filesystem::copy(kBad / f, dir / f);
  for (const char* sig : {"INT", "TERM"}) {
    // A long video (10,000 s of plan, 300,000 frames), interrupted once its temporary exists.
    const std::string cmd =
        "cd '" + dir.path().string() + "' && (" + testing::wfsimBinary() +
        " render good.yaml plan-good.yaml --to 10000 --size 64x64 -o run.mp4 "
        ">/dev/null 2>&1 & pid=$!; for i in $(seq 1 200); do ls -a | grep -q '^\\.run\\.mp4\\.' "
        "&& break; sleep 0.05; done; sleep 0.3; kill -" +
        sig + " $pid; wait $pid; echo exit $?)";
    const auto r = testing::runCommand(cmd);
    // Ended by the signal (128 + its number), not by a refusal of the command line.
    EXPECT_NE(r.out.find(std::string("exit ") + (sig[0] == 'I' ? "130" : "143")), std::string::npos)
        << sig << ": " << r.out;
    EXPECT_EQ(temporariesOf(dir.path(), "run.mp4"), 0) << sig;
    EXPECT_FALSE(std::filesystem::exists(dir / "run.mp4")) << sig;
  }
  testing::writeText(dir / ".still.png.AbC123", "left by a killed run");
  const auto r =
      testing::runWfsim("render good.yaml plan-good.yaml --at 1 -o still.png", dir.path().string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(temporariesOf(dir.path(), "still.png"), 0);
}

// Issue 33, 6: a frames render interrupted part way leaves its folder marked incomplete.
TEST(Hardening, InterruptedFramesRenderIsMarkedIncomplete) {
  testing::TempDir dir;
  for (const char* f : {"good.yaml", "ok.map", "plan-good.yaml"})
    std::filesystem::copy(kBad / f, dir / f);
  const std::string cmd =
      "cd '" + dir.path().string() + "' && (" + testing::wfsimBinary() +
      " render good.yaml plan-good.yaml --to 10000 --size 64x64 -o frames/ >/dev/null 2>&1 & "
      "pid=$!; for i in $(seq 1 200); do test -e frames/frame_000002.png && break; sleep 0.05; "
      "done; kill -INT $pid; wait $pid; echo exit $?)";
  const auto r = testing::runCommand(cmd);
  EXPECT_NE(r.out.find("exit 130"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000002.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "INCOMPLETE"));
  // A finished render removes the mark, and the interrupted run's frames beyond its own.
  const auto again =
      testing::runWfsim("render good.yaml plan-good.yaml --to 1 --fps 2 --size 64x64 -o frames/",
                        dir.path().string());
  EXPECT_EQ(again.exitCode, 0) << again.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "INCOMPLETE"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000003.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000002.png"));
}

}  // namespace
}  // namespace wfsim

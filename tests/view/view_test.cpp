// The `wfsim view` page in a real browser: headless Chromium (Debian's chromium) driven through
// its DevTools protocol by tests/view/cdp_driver.py (Debian's python3-websocket).

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "render/render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/style.hpp"
#include "wfsim/render/task_state.hpp"

namespace wfsim {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Driven {
  int exitCode = -1;
  double loadMs = -1.0;
  std::vector<std::string> values;  // one JSON value per step
  std::string out;
};

class ViewBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::runCommand("command -v chromium").exitCode != 0) {
      GTEST_SKIP()
          << "chromium is not installed (Debian package chromium; tools/setup installs it)";
    }
    if (testing::runCommand("/usr/bin/python3 -c 'import websocket'").exitCode != 0) {
      GTEST_SKIP()
          << "python3-websocket is not installed (Debian package; tools/setup installs it)";
    }
  }

  void writeRun(const Scenario& s, const Plan& p) const {
    std::ofstream out(dir / "s.yaml");
    writeScenarioYaml(out, s);
    out.close();
    writePlanFile(dir / "p.yaml", p);
  }

  std::string page(const std::string& args) const {
    const auto r = testing::runWfsim("view s.yaml p.yaml " + args, dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.out;
    return (dir / "run.html").string();
  }

  static Driven drive(const std::string& page, const std::vector<std::string>& steps) {
    std::string command =
        (testing::sourceDir() / "tests" / "view" / "cdp_driver.py").string() + " " + quoted(page);
    for (const std::string& s : steps) command += " " + quoted(s);
    Driven d;
    const auto r = testing::runCommand(command);
    d.exitCode = r.exitCode;
    d.out = r.out;
    std::istringstream lines(r.out);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.rfind("{\"load_ms\": ", 0) == 0) {
        d.loadMs = std::stod(line.substr(12));
      } else if (d.loadMs >= 0.0) {
        d.values.push_back(line);
      }
    }
    return d;
  }

  static std::string rgb(render::Rgba c) {
    return "\"" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) +
           "\"";
  }

  // The canvas pixel under world point (x, y) at time t, as "r,g,b".
  static std::string pixelStep(double t, double x, double y) {
    std::ostringstream js;
    js << "eval:(() => { wfsim.pause(); wfsim.setTime(" << t << "); wfsim.draw();"
       << " const p = wfsim.toCanvas(" << x << ", " << y << ");"
       << " const d = document.getElementById('canvas').getContext('2d')"
       << ".getImageData(Math.floor(p[0]), Math.floor(p[1]), 1, 1).data;"
       << " return d[0] + ',' + d[1] + ',' + d[2]; })()";
    return js.str();
  }

  testing::TempDir dir;
};

TEST_F(ViewBrowser, ARobotIsDrawnWhereThePlanSaysAndClickingItShowsItsName) {
  writeRun(testing::smallScenario(), testing::smallPlan());
  const std::string html = page("-o run.html");
  // Robot 0 drives along row 4 from (1, 4) at t = 0 to (8, 4) at t = 7.
  const Driven d =
      drive(html, {pixelStep(1.0, 2.0, 4.0), pixelStep(5.0, 6.0, 4.0), pixelStep(5.0, 2.2, 4.0),
                   "click:(wfsim.setTime(1), wfsim.draw(), wfsim.toCanvas(2, 4))",
                   "eval:document.getElementById('info').textContent", "eval:wfsim.selected()",
                   "eval:document.getElementById('tip').textContent",
                   "eval:document.getElementById('hints').textContent"});
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), 8u) << d.out;
  EXPECT_EQ(d.values[0], rgb(render::robotColor(0))) << "robot 0 at (2, 4) at t = 1";
  EXPECT_EQ(d.values[1], rgb(render::robotColor(0))) << "robot 0 at (6, 4) at t = 5";
  EXPECT_EQ(d.values[2], rgb(render::kFreeColor)) << "the travelled path is not drawn";
  EXPECT_NE(d.values[4].find("agent0"), std::string::npos) << d.values[4];
  EXPECT_NE(d.values[4].find("arrival7.00 s"), std::string::npos) << d.values[4];
  EXPECT_EQ(d.values[5], "0");
  EXPECT_EQ(d.values[6], "\"agent0\"");  // the hover tooltip
  // The page says how to pan, zoom and play.
  for (const char* hint : {"drag: pan", "wheel: zoom", "space", "play/pause", "click a robot"}) {
    EXPECT_NE(d.values[7].find(hint), std::string::npos) << hint << " in " << d.values[7];
  }
}

// A lifelong run's tasks as the renderer draws them (render/src/task_state.cpp): the page's count
// of waiting, carried and delivered tasks is the renderer's at every time, a waiting pickup is a
// load on the floor and a loaded robot carries one.
TEST_F(ViewBrowser, LifelongTasksAreDrawnAsTheRendererDrawsThem) {
  const Scenario s = testing::lifelongScenario();
  LifelongRun run;
  run.plan = testing::lifelongPlan();
  run.log = testing::lifelongLog();
  std::ostringstream scenarioText, runText;
  writeScenarioYaml(scenarioText, s);
  writeLifelongRun(runText, s, run);
  testing::writeText(dir / "s.yaml", scenarioText.str());
  testing::writeText(dir / "p.yaml", runText.str());
  const std::string html = page("-o run.html");
  std::vector<std::string> steps;
  const std::vector<double> times = {0.2, 1.0, 3.0, 5.0, 7.5};
  for (double t : times) {
    steps.push_back("eval:(wfsim.pause(), wfsim.setTime(" + std::to_string(t) +
                    "), wfsim.taskState())");
  }
  steps.push_back(pixelStep(1.0, 3.0, 4.0));  // task0's load waits at its pickup (3, 4)
  steps.push_back(pixelStep(5.0, 6.0, 4.0));  // agent0 carries it at (6, 4)
  // The delivery marker at (8, 4): an outline in agent0's colour.
  steps.push_back(
      "eval:(() => { wfsim.pause(); wfsim.setTime(5); wfsim.draw(); const p = wfsim.toCanvas(8, "
      "4), s = wfsim.view.scale, x = p[0] - Math.max(2, 0.4 * s) + Math.max(1.5, 0.12 * s) / 2;"
      " const d = document.getElementById('canvas').getContext('2d').getImageData(Math.floor(x), "
      "Math.floor(p[1]), 1, 1).data; return d[0] + ',' + d[1] + ',' + d[2]; })()");
  steps.push_back("eval:wfsim.robotState(0).carrying");
  steps.push_back("eval:document.getElementById('legend').textContent");
  const Driven d = drive(html, steps);
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), times.size() + 5) << d.out;
  for (std::size_t k = 0; k < times.size(); ++k) {
    render::FrameState state = render::frameStateAt(s, run.plan, nullptr, times[k]);
    render::addTaskState(state, s, run.log);
    int waiting = 0, carried = 0;
    for (const render::TaskMarker& m : state.tasks) ++(m.pickup ? waiting : carried);
    EXPECT_EQ(d.values[k], "{\"delivered\": " + std::to_string(state.delivered) +
                               ", \"waiting\": " + std::to_string(waiting) +
                               ", \"carried\": " + std::to_string(carried) + "}")
        << "t = " << times[k];
  }
  EXPECT_EQ(d.values[times.size()], rgb(render::kLoadColor));
  EXPECT_EQ(d.values[times.size() + 1], rgb(render::kLoadColor));
  EXPECT_EQ(d.values[times.size() + 2], rgb(render::robotColor(0)));
  EXPECT_EQ(d.values[times.size() + 3], "true");
  for (const char* item : {"parking", "pickup", "delivery", "loaded"}) {
    EXPECT_NE(d.values[times.size() + 4].find(item), std::string::npos) << item;
  }
}

// Above 500 robots only the hovered and the selected robot show their paths ahead: robot 0 drives
// along an empty row while 600 others stand at their goals.
TEST_F(ViewBrowser, AboveFiveHundredRobotsPathsShowOnHoverAndSelection) {
  Scenario s;
  s.map = GridMap(60, 50);
  s.agents.push_back({"agent0", {1, 1}, {58, 1}});
  for (int i = 1; i <= 600; ++i) {
    const Cell c{1 + 2 * ((i - 1) % 29), 6 + 2 * ((i - 1) / 29)};
    s.agents.push_back({"agent" + std::to_string(i), c, c});
  }
  writeRun(s, testing::straightLinePlan(s));
  const std::string html = page("-o run.html");
  const std::string ahead = pixelStep(10.0, 40.0, 1.0);  // on robot 0's path, ahead of it
  const Driven d = drive(
      html, {ahead, "eval:(wfsim.hover(0), 1)", ahead, "eval:(wfsim.hover(-1), wfsim.select(0), 1)",
             ahead, "eval:(wfsim.select(-1), 1)", ahead});
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), 7u) << d.out;
  EXPECT_EQ(d.values[0], rgb(render::kFreeColor)) << "no path while nobody hovers or selects";
  EXPECT_NE(d.values[2], rgb(render::kFreeColor)) << "the hovered robot's path";
  EXPECT_NE(d.values[4], rgb(render::kFreeColor)) << "the selected robot's path";
  EXPECT_EQ(d.values[6], rgb(render::kFreeColor));
}

// "waiting" marks planned waits only: a robot waiting at its start before it leaves, not one
// that stops at its goal before leaving again, drives slowly, stands at its goal for good, or is
// stopped by a delay on its way.
TEST_F(ViewBrowser, WaitingIsShownForPlannedWaitsOnly) {
  Scenario s;
  s.map = GridMap(12, 8);
  s.agents.push_back({"agent0", {1, 1}, {5, 1}});
  s.agents.push_back({"agent1", {1, 3}, {3, 3}});
  s.agents.push_back({"agent2", {1, 5}, {6, 5}, kDefaultRadius, 1.0});
  Plan p;
  p.stats.set("algorithm", std::string("hand-made"));
  // agent0 waits at its start until t = 3; agent1 reaches its goal at 2, stays there until 4,
  // steps aside and is back at 6; agent2 drives at half speed, from t = 0 to 10.
  p.schedule.push_back(
      testing::straight("agent0", {{0, Vec2(1, 1)}, {3, Vec2(1, 1)}, {7, Vec2(5, 1)}}));
  p.schedule.push_back(testing::straight(
      "agent1",
      {{0, Vec2(1, 3)}, {2, Vec2(3, 3)}, {4, Vec2(3, 3)}, {5, Vec2(3, 4)}, {6, Vec2(3, 3)}}));
  p.schedule.push_back(testing::straight("agent2", {{0, Vec2(1, 5)}, {10, Vec2(6, 5)}}));
  writeRun(s, p);
  const auto sim = testing::runWfsim("simulate s.yaml p.yaml --delay agent2:4:2 -o sim.yaml",
                                     dir.path().string());
  ASSERT_EQ(sim.exitCode, 0) << sim.out;
  const auto waiting = [](double t, int i) {
    return "eval:(wfsim.pause(), wfsim.setTime(" + std::to_string(t) + "), wfsim.robotState(" +
           std::to_string(i) + ").waiting)";
  };
  const std::vector<std::string> steps = {waiting(0, 0), waiting(1.5, 0), waiting(5, 0),
                                          waiting(8, 0), waiting(0, 1),   waiting(3, 1),
                                          waiting(0, 2), waiting(5, 2)};
  const Driven plain = drive(page("-o run.html"), steps);
  ASSERT_EQ(plain.exitCode, 0) << plain.out;
  EXPECT_EQ(plain.values, (std::vector<std::string>{"true", "true", "false", "false", "false",
                                                    "false", "false", "false"}));
  // Executed with the delay, agent2 stands still from 4 to 6: stopped, not waiting.
  const Driven delayed =
      drive(page("--sim sim.yaml -o run.html"), {waiting(5, 2), waiting(1.5, 0)});
  ASSERT_EQ(delayed.exitCode, 0) << delayed.out;
  EXPECT_EQ(delayed.values, (std::vector<std::string>{"false", "true"}));
}

TEST_F(ViewBrowser, TheContactListOfACollidingRunIsNotEmptyAndJumpsToTheContact) {
  Scenario s;
  s.map = GridMap(10, 6);
  s.agents.push_back({"agent0", {1, 3}, {8, 3}});
  s.agents.push_back({"agent1", {4, 1}, {4, 5}});
  Plan p;
  p.stats.set("algorithm", std::string("hand-made"));
  p.schedule.push_back(testing::straight("agent0", {{0, Vec2(1, 3)}, {7, Vec2(8, 3)}}));
  // agent1 cuts through row 3 at full speed just as agent0 passes x = 4.5.
  p.schedule.push_back(testing::straight(
      "agent1", {{0, Vec2(4, 1)}, {1.5, Vec2(4, 1)}, {3.5, Vec2(4, 3)}, {5.5, Vec2(4, 5)}}));
  writeRun(s, p);
  const auto sim = testing::runWfsim("simulate s.yaml p.yaml -o sim.yaml", dir.path().string());
  ASSERT_EQ(sim.exitCode, 0) << sim.out;
  ASSERT_EQ(sim.out.find("detect: 0 contacts"), std::string::npos) << sim.out;
  const std::string html = page("--sim sim.yaml -o run.html");
  const Driven d =
      drive(html, {"eval:document.querySelectorAll('#contacts li').length",
                   "eval:document.querySelector('#contacts li').textContent",
                   "eval:(document.querySelector('#contacts li').click(), wfsim.time())",
                   "eval:wfsim.selected()"});
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), 4u) << d.out;
  EXPECT_GE(std::stoi(d.values[0]), 1);
  EXPECT_NE(d.values[1].find("agent0 x agent1"), std::string::npos) << d.values[1];
  const double at = std::stod(d.values[2]);
  EXPECT_GT(at, 2.0);  // the contact's moment, near t = 3.5
  EXPECT_LT(at, 5.0);
  EXPECT_EQ(d.values[3], "0");
}

// Figures for the report, asserted loosely: the page size of a real 250-robot plan, the time to
// open it, and the frame rate with 2000 robots playing (requestAnimationFrame timing).
TEST_F(ViewBrowser, LoadTimeAndFrameRateAreMeasured) {
  const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
  auto r = testing::runWfsim("generate --map " + map + " --agents 250 --seed 1 -o s.yaml",
                             dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("plan s.yaml --algo c-repair -o p.yaml", dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string html = page("-o run.html");
  const auto bytes = std::filesystem::file_size(html);
  EXPECT_LT(bytes, 3u << 20) << "a 250-robot page should be a few hundred KiB";
  const Driven small = drive(html, {"eval:wfsim.N"});
  ASSERT_EQ(small.exitCode, 0) << small.out;
  EXPECT_EQ(small.values.at(0), "250");

  Scenario big;
  big.map = GridMap(120, 60);
  for (int i = 0; i < 2000; ++i) {
    const int x = 10 + i % 100, row = i / 100;  // 20 rows of 100
    big.agents.push_back(
        {"agent" + std::to_string(i), {x, 2 * row + 10}, {109 - (x - 10), 2 * row + 11}});
  }
  writeRun(big, testing::straightLinePlan(big));
  const std::string bigHtml = page("-o run.html");
  const Driven d = drive(bigHtml, {"eval:wfsim.N", "eval:wfsim.measureFps(3000)"});
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), 2u) << d.out;
  EXPECT_EQ(d.values[0], "2000");
  std::cout << "250 robots: page " << bytes / 1024 << " KiB, opened and first frame drawn in "
            << small.loadMs << " ms\n2000 robots: opened in " << d.loadMs << " ms, playing "
            << d.values[1] << "\n";
  RecordProperty("load_ms_250", std::to_string(small.loadMs));
  RecordProperty("fps_2000", d.values[1]);
  EXPECT_LT(small.loadMs, 30000.0);
  EXPECT_NE(d.values[1].find("\"frames\""), std::string::npos);
}

// A unit-step run as a LoRR warehouse gives (tests/view/synthetic_run.py: 2000 robots, 500 steps
// of straight runs, turns and waits): the page holds its motion in about a byte a waypoint, puts
// every robot where the plan does, and plays; its size and frame rate are printed.
TEST_F(ViewBrowser, AUnitStepRunTakesAboutAByteAWaypoint) {
  const std::string map = (testing::scenarioDir() / "warehouse-20-40-10-2-2.map").string();
  const auto g =
      testing::runCommand((testing::sourceDir() / "tests" / "view" / "synthetic_run.py").string() +
                          " " + map + " 2000 500 7 " + dir.path().string());
  ASSERT_EQ(g.exitCode, 0) << g.out;
  const std::string html = page("-o run.html");
  const Plan plan = readPlanFile(dir / "p.yaml");
  std::size_t waypoints = 0;
  for (const AgentPlan& a : plan.schedule) waypoints += a.trajectory.points.size();
  const auto bytes = std::filesystem::file_size(html);
  std::vector<std::string> steps = {"eval:wfsim.waypoints"};
  const std::vector<int> robots = {0, 777, 1999};
  for (int i : robots) {
    steps.push_back("eval:(wfsim.pause(), wfsim.setTime(321.5), wfsim.position(" +
                    std::to_string(i) + ").join(','))");
  }
  steps.push_back("eval:wfsim.measureFps(3000)");
  const Driven d = drive(html, steps);
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), robots.size() + 2) << d.out;
  const double kept = std::stod(d.values[0]);
  EXPECT_LE(kept, static_cast<double>(waypoints));
  // Robot metadata (names, cells, times) is some 60 bytes a robot; the motion about a byte.
  EXPECT_LT(static_cast<double>(bytes), 1.6 * kept + 100.0 * 2000 + 100'000) << bytes;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const Vec2 p = plan.schedule[robots[k]].trajectory.positionAt(321.5);
    std::ostringstream expected;
    expected << "\"" << p.x() << "," << p.y() << "\"";
    EXPECT_EQ(d.values[k + 1], expected.str()) << "robot " << robots[k];
  }
  std::cout << "2000 robots, 500 unit steps: " << waypoints << " waypoints (" << kept
            << " kept), page " << bytes / 1024 << " KiB (" << static_cast<double>(bytes) / kept
            << " bytes a waypoint), opened in " << d.loadMs << " ms, playing " << d.values.back()
            << "\n";
  RecordProperty("fps_2000_unit_steps", d.values.back());
}

}  // namespace
}  // namespace wfsim

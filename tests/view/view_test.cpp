// The `wfsim view` page in a real browser: headless Chromium (Debian's chromium) driven through
// its DevTools protocol by tests/view/cdp_driver.py (Debian's python3-websocket).

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "render/render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/render/style.hpp"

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
                   "eval:document.getElementById('tip').textContent"});
  ASSERT_EQ(d.exitCode, 0) << d.out;
  ASSERT_EQ(d.values.size(), 7u) << d.out;
  EXPECT_EQ(d.values[0], rgb(render::robotColor(0))) << "robot 0 at (2, 4) at t = 1";
  EXPECT_EQ(d.values[1], rgb(render::robotColor(0))) << "robot 0 at (6, 4) at t = 5";
  EXPECT_EQ(d.values[2], rgb(render::kFreeColor)) << "the travelled path is not drawn";
  EXPECT_NE(d.values[4].find("agent0"), std::string::npos) << d.values[4];
  EXPECT_NE(d.values[4].find("arrival7.00 s"), std::string::npos) << d.values[4];
  EXPECT_EQ(d.values[5], "0");
  EXPECT_EQ(d.values[6], "\"agent0\"");  // the hover tooltip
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

}  // namespace
}  // namespace wfsim

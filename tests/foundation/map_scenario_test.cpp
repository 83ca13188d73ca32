#include <gtest/gtest.h>

#include <sstream>

#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim {
namespace {

using testing::scenarioDir;

TEST(GridMap, ShippedWarehouseHasThePaperLayout) {
  const GridMap map = loadMovingAiMap(scenarioDir() / "warehouse-70x46.map");
  EXPECT_EQ(map.width(), 70);
  EXPECT_EQ(map.height(), 46);
  for (int y : {6, 7, 14, 15, 22, 23, 30, 31, 38, 39}) {
    for (int x = 0; x < 70; ++x) {
      const bool shelf = (x >= 13 && x <= 32) || (x >= 37 && x <= 56);
      EXPECT_EQ(map.blocked({x, y}), shelf) << x << "," << y;
    }
  }
  EXPECT_EQ(map.freeCellCount(), 70 * 46 - 5 * 2 * 2 * 20);
  EXPECT_TRUE(map.blocked({-1, 0}));
  EXPECT_TRUE(map.blocked({70, 0}));
}

TEST(GridMap, ParsesAllMovingAiCharacters) {
  std::istringstream in("type octile\nheight 2\nwidth 4\nmap\n.GS@\nOTW.\n");
  const GridMap map = parseMovingAiMap(in, "x.map");
  EXPECT_FALSE(map.blocked({0, 0}));
  EXPECT_FALSE(map.blocked({1, 0}));
  EXPECT_FALSE(map.blocked({2, 0}));
  EXPECT_TRUE(map.blocked({3, 0}));
  EXPECT_TRUE(map.blocked({0, 1}));
  EXPECT_TRUE(map.blocked({1, 1}));
  EXPECT_TRUE(map.blocked({2, 1}));
  EXPECT_FALSE(map.blocked({3, 1}));
}

TEST(Scenario, YamlWithMapFileAndDefaults) {
  testing::TempDir dir;
  testing::writeText(dir / "tiny.map", "type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n");
  testing::writeText(dir / "s.yaml",
                     "map: tiny.map\nspeed: 2\nagents:\n  - {start: [0, 0], goal: [2, 2]}\n"
                     "  - {name: bob, start: [2, 0], goal: [0, 2], radius: 0.25}\n");
  const Scenario s = loadScenario(dir / "s.yaml");
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].name, "agent0");
  EXPECT_EQ(s.agents[1].name, "bob");
  EXPECT_DOUBLE_EQ(s.agents[0].radius, kDefaultRadius);
  EXPECT_DOUBLE_EQ(s.agents[1].radius, 0.25);
  EXPECT_DOUBLE_EQ(s.agents[0].speed, 2.0);
  EXPECT_TRUE(s.map.blocked({1, 1}));
  EXPECT_EQ(s.mapFile, "tiny.map");
}

TEST(Scenario, InlineMapAndRoundTrip) {
  testing::TempDir dir;
  testing::writeText(dir / "s.yaml",
                     "map: {dimensions: [4, 3], obstacles: [[1, 1], [2, 1]]}\n"
                     "agents:\n  - {name: a, start: [0, 0], goal: [3, 2]}\n");
  const Scenario s = loadScenario(dir / "s.yaml");
  EXPECT_EQ(s.map.width(), 4);
  EXPECT_TRUE(s.map.blocked({2, 1}));
  std::ostringstream out;
  writeScenarioYaml(out, s);
  testing::writeText(dir / "t.yaml", out.str());
  const Scenario t = loadScenario(dir / "t.yaml");
  EXPECT_EQ(t.map.blockedMask(), s.map.blockedMask());
  ASSERT_EQ(t.agents.size(), 1u);
  EXPECT_EQ(t.agents[0].goal, (Cell{3, 2}));
}

TEST(Scenario, MovingAiScenTakesTheFirstRows) {
  testing::TempDir dir;
  testing::writeText(dir / "tiny.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n");
  testing::writeText(dir / "s.scen",
                     "version 1\n0\ttiny.map\t3\t3\t0\t0\t2\t2\t4\n"
                     "0\ttiny.map\t3\t3\t2\t0\t0\t2\t4\n0\ttiny.map\t3\t3\t1\t1\t1\t0\t1\n");
  const Scenario s = loadScenario(dir / "s.scen", 2);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[1].start, (Cell{2, 0}));
  EXPECT_THROW(loadScenario(dir / "s.scen", 4), InputError);
}

}  // namespace
}  // namespace wfsim

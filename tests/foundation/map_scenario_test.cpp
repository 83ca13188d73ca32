#include <gtest/gtest.h>

#include <sstream>

#include "io/schedule_lines.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/wfi.hpp"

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

// A generated instance written as a .scen reads back with the same endpoints, and its rows carry
// the 4-connected distances; what a .scen cannot hold is refused.
TEST(Scenario, WrittenScenReadsBackTheSameInstance) {
  testing::TempDir dir;
  const GridMap map = loadMovingAiMap(scenarioDir() / "warehouse-70x46.map");
  const Scenario s = generateWellFormed(map, "w.map", 30, 7, Layout::kRandom);
  std::ostringstream text;
  writeMovingAiScen(text, s, "w.map", "s.scen");
  const Scenario back = parseMovingAiScen(text.str(), "s.scen", 0, [&](const std::string& column) {
    EXPECT_EQ(column, "w.map");
    return map;
  });
  ASSERT_EQ(back.agents.size(), s.agents.size());
  GridDistance distance(map);
  std::istringstream rows(text.str());
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "version 1");
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    EXPECT_EQ(back.agents[i].start, s.agents[i].start);
    EXPECT_EQ(back.agents[i].goal, s.agents[i].goal);
    ASSERT_TRUE(std::getline(rows, line));
    const int d = distance(s.agents[i].start, s.agents[i].goal);
    EXPECT_EQ(line.substr(line.rfind('\t') + 1), std::to_string(d));
    EXPECT_EQ(line.substr(0, line.find('\t')), std::to_string(d / 4));
  }
  Scenario odd = s;
  odd.agents[3].radius = 0.3;
  std::ostringstream ignored;
  EXPECT_THROW(writeMovingAiScen(ignored, odd, "w.map", "s.scen"), InputError);
  EXPECT_THROW(writeMovingAiScen(ignored, s, "w\tmap", "s.scen"), InputError);
}

// What parseScenarioYaml makes of a text, or its message (numbers exact).
std::string scenarioReadingOf(const std::string& text, bool treeOnly) {
  try {
    const Scenario s =
        treeOnly ? parseScenarioYamlTree(text, "s.yaml") : parseScenarioYaml(text, "s.yaml");
    std::ostringstream out;
    out.precision(17);
    for (const Agent& a : s.agents) out << a.name << " " << a.radius << " " << a.speed << "\n";
    writeScenarioYaml(out, s);
    return out.str();
  } catch (const InputError& e) {
    return std::string("refused: ") + e.what();
  }
}

// Scenarios in the writer's form (agents read line by line) come back as yaml-cpp reads them.
TEST(Scenario, WrittenAgentsReadAsTheTreeReadsThem) {
  Rng rng(3);
  const std::vector<std::string> names = {"agent", "r_", "a.b/c-", "null", "a b", "\"q\"", "é"};
  for (int round = 0; round < 30; ++round) {
    Scenario s;
    s.map = GridMap(12, 9);
    s.map.setBlocked({5, 4}, true);
    bool plain = true;
    for (int i = 0; i < 1 + static_cast<int>(rng.below(6)); ++i) {
      Agent a;
      const std::size_t pick = rng.below(names.size());
      plain = plain && pick < 3;
      a.name = names[pick] + std::to_string(i);
      a.start = {i, 0};
      a.goal = {11 - i, 8};
      if (rng.below(2)) a.radius = rng.uniform(0.01, 0.5);
      if (rng.below(2)) a.speed = rng.uniform(0.1, 10.0);
      s.agents.push_back(a);
    }
    std::ostringstream text;
    writeScenarioYaml(text, s);
    if (plain) {
      EXPECT_TRUE(splitAgentLines(text.str())) << "not read line by line:\n" << text.str();
    }
    const std::string fast = scenarioReadingOf(text.str(), false);
    EXPECT_EQ(fast.rfind("refused", 0), std::string::npos) << fast;
    EXPECT_EQ(fast, scenarioReadingOf(text.str(), true));
  }
}

// Texts near the writer's form, good and bad: the line reader gives way to yaml-cpp, so the
// scenario or the one-line message is the same as before it existed.
TEST(Scenario, OtherAgentSpellingsReadAsTheTreeReadsThem) {
  const std::string head = "map: {dimensions: [4, 3], obstacles: []}\nagents:\n";
  const std::string a = "  - {name: a, start: [0, 0], goal: [3, 2]}\n";
  const std::vector<std::string> texts = {
      head + a + "  - {name: b, start: [1, 0], goal: [2, 2], radius: 0}\n",     // not positive
      head + a + "  - {name: b, start: [1, 0], goal: [2, 2], speed: -1}\n",     // not positive
      head + a + "  - {name: b, start: [1, 0], goal: [2, 2], radius: .inf}\n",  // not finite
      head + a + "  - {name: b, start: [01, 0], goal: [2, 2]}\n",               // not the writer's
      head + a + "  - {name: b, start: [1, 0], goal: [2, 2], speed: 2, radius: 0.3}\n",
      head + a + "  - {name: null, start: [1, 0], goal: [2, 2]}\n",  // a name it quotes
      head + a + "  - {name: a, start: [1, 0], goal: [2, 2]}\n",     // a name twice
      head + a + "  - {name: b, start: [3, 2], goal: [2, 2]}\n",     // a start on a goal
      head + a + "  - {name: b, start: [9, 0], goal: [2, 2]}\n",     // out of bounds
      head + a + "  - {name: b, start: [1, 0], goal: [2, 2]} # c\n",
      head + a + "  # a comment\n",
      head + a + "\n  - {name: b, start: [1, 0], goal: [2, 2]}\n",  // a blank line
      head + "  - {name: a, start: [0, 0], goal: [3, 2]}\r\n",      // CRLF
      head + a + "agents:\n" + a,                                   // a second section
      head + a + "radius: 0.6\n",                                   // a default refused
      head + a + "speed: 4\n",                                      // a default taken
      head + a + "tasks: []\n",                                     // lifelong
      head + a + "---\nagents: []\n",                               // a second document
      "map: {dimensions: [4, 3], obstacles: []}\nnote: \"x\nagents:\n" + a + "  \"\n",
      "agents:\n" + a + "map: {dimensions: [4, 3]}\nmap: {dimensions: [4, 3]}\n",
  };
  for (const std::string& text : texts) {
    EXPECT_EQ(scenarioReadingOf(text, false), scenarioReadingOf(text, true)) << text;
  }
}

}  // namespace
}  // namespace wfsim

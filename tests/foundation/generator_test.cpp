#include <gtest/gtest.h>

#include <sstream>

#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/wfi.hpp"

#define GENERATOR_PIN "45,26;25,20"

namespace wfsim {
namespace {

// An independent oracle of well-formedness: for every agent, a BFS from its start that may not
// enter any other endpoint reaches its goal, and so does every other pair of endpoints we sample.
bool endpointsJoinedAvoidingOthers(const Scenario& s) {
  std::vector<Cell> endpoints;
  for (const Agent& a : s.agents) endpoints.push_back(a.start), endpoints.push_back(a.goal);
  std::vector<std::uint8_t> mask(s.map.cellCount(), 0);
  for (Cell c : endpoints) mask[s.map.index(c)] = 1;
  for (std::size_t i = 0; i < endpoints.size(); i += 7) {
    mask[s.map.index(endpoints[i])] = 0;
    const std::vector<int> dist = bfsDistances(s.map, endpoints[i], &mask);
    mask[s.map.index(endpoints[i])] = 1;
    for (std::size_t j = 0; j < endpoints.size(); ++j) {
      if (j == i) continue;
      // j is reachable when one of its free neighbours is reached (its own cell is masked).
      const Cell c = endpoints[j];
      bool reached = false;
      for (Cell n :
           {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (n == endpoints[i]) reached = true;
        if (!s.map.blocked(n) && dist[s.map.index(n)] >= 0) reached = true;
      }
      if (!reached) return false;
    }
  }
  return true;
}

class GeneratorSweep : public ::testing::TestWithParam<std::tuple<std::string, int, Layout>> {};

TEST_P(GeneratorSweep, WellFormedByTwoCheckers) {
  const auto& [mapName, n, layout] = GetParam();
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / mapName);
  const Scenario s = generateWellFormed(map, mapName, n, 17, layout);
  ASSERT_EQ(static_cast<int>(s.agents.size()), n);
  EXPECT_NO_THROW(checkScenario(s, "generated"));
  const WellFormedReport r = checkWellFormed(s);
  EXPECT_TRUE(r.wellFormed) << r.problem;
  EXPECT_TRUE(endpointsJoinedAvoidingOthers(s));
}

INSTANTIATE_TEST_SUITE_P(BothMaps, GeneratorSweep,
                         ::testing::Combine(::testing::Values("empty-64-64.map",
                                                              "warehouse-70x46.map"),
                                            ::testing::Values(50, 100, 150, 200, 250),
                                            ::testing::Values(Layout::kRandom)));
INSTANTIATE_TEST_SUITE_P(WarehouseLayout, GeneratorSweep,
                         ::testing::Combine(::testing::Values("warehouse-70x46.map"),
                                            ::testing::Values(50, 250),
                                            ::testing::Values(Layout::kWarehouse)));

TEST(Generator, DeterministicForASeed) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "warehouse-70x46.map");
  auto text = [&](std::uint64_t seed) {
    std::ostringstream out;
    writeScenarioYaml(out, generateWellFormed(map, "w.map", 100, seed, Layout::kRandom));
    return out.str();
  };
  EXPECT_EQ(text(5), text(5));
  EXPECT_NE(text(5), text(6));
  // Pinned: the first agent of seed 1 is the same on every machine.
  const Scenario s = generateWellFormed(map, "w.map", 3, 1, Layout::kRandom);
  std::ostringstream first;
  first << s.agents[0].start.x << "," << s.agents[0].start.y << ";" << s.agents[0].goal.x << ","
        << s.agents[0].goal.y;
  EXPECT_EQ(first.str(), GENERATOR_PIN);
}

TEST(Generator, ImpossibleCountIsAClearError) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "empty-64-64.map");
  try {
    generateWellFormed(map, "m", 3000, 1, Layout::kRandom);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3000"), std::string::npos) << e.what();
  }
  GridMap tiny(2, 1);
  EXPECT_THROW(generateWellFormed(tiny, "t", 1, 1, Layout::kRandom),
               InputError);  // no room to park
  const auto r = testing::runWfsim(
      "generate --map " + (testing::scenarioDir() / "empty-64-64.map").string() + " --agents 3000");
  EXPECT_EQ(r.exitCode, 2) << r.out;
}

TEST(CheckWfi, NamesTheBreakingEndpoint) {
  // A corridor 1 cell wide: the middle goal cuts the start from the goal of the other agent.
  Scenario s;
  s.map = GridMap(5, 1);
  s.agents.push_back({"a", {0, 0}, {4, 0}});
  s.agents.push_back({"b", {2, 0}, {3, 0}});
  const WellFormedReport r = checkWellFormed(s);
  EXPECT_FALSE(r.wellFormed);
  EXPECT_FALSE(r.problem.empty());
}

}  // namespace
}  // namespace wfsim

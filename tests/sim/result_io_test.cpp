#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "sim_test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {
namespace {

SimResult sampleResult() {
  SimResult r;
  r.robotContacts = 1;
  r.wallContacts = 1;
  r.contacts.push_back({0.1, 0.30000000000000004, 0, 1, {}, Vec2(1.0 / 3, -2.5), 0.7071});
  r.contacts.push_back({2.0, 2.0, 1, -1, {-1, 4}, Vec2(0.5, 4.0), 1e-4 + 1e-17});
  r.maxTrackingError = 1.25e-7;
  r.simulatedTime = 12.5;
  r.wallTime = 0.031;
  r.steps = 3000;
  r.realTimeFactor = 403.2258064516129;
  r.disagreements = 1;
  r.disagreementList.push_back({1.5, 0, 1, {}, true, 2e-4, -0.01});
  r.mode = Mode::kPhysical;
  r.hz = 240;
  r.tolerance = 1e-4;
  r.delays = {{1, 2.5, 0.1 + 0.2}};
  r.slowdown = Slowdown{0.25, 1.5, 18446744073709551615ull};
  return r;
}

TEST(ResultIo, RoundTripsExactlyWithAwkwardAgentNames) {
  Scenario s = testing::openScenario(3, 3, {{{0, 0}, {1, 0}}, {{2, 2}, {2, 1}}});
  s.agents[0].name = "robot: \"one\" #1";
  s.agents[1].name = "true";
  const testing::TempDir dir;
  const SimResult r = sampleResult();
  writeSimResultFile(dir / "r.yaml", r, s);
  const SimResult back = readSimResultFile(dir / "r.yaml", s);
  EXPECT_EQ(back.robotContacts, r.robotContacts);
  EXPECT_EQ(back.wallContacts, r.wallContacts);
  ASSERT_EQ(back.contacts.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.contacts[i].start, r.contacts[i].start);
    EXPECT_EQ(back.contacts[i].end, r.contacts[i].end);
    EXPECT_EQ(back.contacts[i].a, r.contacts[i].a);
    EXPECT_EQ(back.contacts[i].b, r.contacts[i].b);
    EXPECT_EQ(back.contacts[i].position, r.contacts[i].position);
    EXPECT_EQ(back.contacts[i].maxDepth, r.contacts[i].maxDepth);
  }
  EXPECT_EQ(back.contacts[1].wallCell, (Cell{-1, 4}));
  EXPECT_EQ(back.maxTrackingError, r.maxTrackingError);
  EXPECT_EQ(back.simulatedTime, r.simulatedTime);
  EXPECT_EQ(back.wallTime, r.wallTime);
  EXPECT_EQ(back.steps, r.steps);
  EXPECT_EQ(back.realTimeFactor, r.realTimeFactor);
  EXPECT_EQ(back.disagreements, 1);
  ASSERT_EQ(back.disagreementList.size(), 1u);
  EXPECT_TRUE(back.disagreementList[0].sweptSaw);
  EXPECT_EQ(back.disagreementList[0].sweptDepth, 2e-4);
  EXPECT_EQ(back.mode, Mode::kPhysical);
  EXPECT_EQ(back.hz, 240.0);
  ASSERT_EQ(back.delays.size(), 1u);
  EXPECT_EQ(back.delays[0].agent, 1);
  EXPECT_EQ(back.delays[0].at, 2.5);
  EXPECT_EQ(back.delays[0].duration, 0.1 + 0.2);
  ASSERT_TRUE(back.slowdown);
  EXPECT_EQ(back.slowdown->probability, 0.25);
  EXPECT_EQ(back.slowdown->factor, 1.5);
  EXPECT_EQ(back.slowdown->seed, 18446744073709551615ull);
  EXPECT_EQ(back.tolerance, 1e-4);
  // No temporary is left beside the result.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(ResultIo, BadFilesAreInputErrors) {
  const Scenario s = testing::openScenario(3, 3, {{{0, 0}, {1, 0}}, {{2, 2}, {2, 1}}});
  const testing::TempDir dir;
  EXPECT_THROW(readSimResultFile(dir / "missing.yaml", s), InputError);
  testing::writeText(dir / "syntax.yaml", "mode: [detect\n");
  EXPECT_THROW(readSimResultFile(dir / "syntax.yaml", s), InputError);
  writeSimResultFile(dir / "good.yaml", sampleResult(), s);
  const std::string good = testing::readText(dir / "good.yaml");
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    testing::writeText(dir / "bad.yaml", text);
    return dir / "bad.yaml";
  };
  EXPECT_THROW(readSimResultFile(broken("a: a0", "a: nobody"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("steps: 3000", "steps: many"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("mode: physical", "mode: dream"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("type: wall", "type: door"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("max_tracking_error", "tracking"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("duration: 0.30000000000000004", "duration: -1"), s),
               InputError);
  EXPECT_THROW(readSimResultFile(broken("factor: 1.5", "factor: 0.5"), s), InputError);
  EXPECT_THROW(readSimResultFile(broken("agent: a1", "agent: nobody"), s), InputError);
}

}  // namespace
}  // namespace wfsim::sim

#include <gtest/gtest.h>

#include <cfloat>
#include <sstream>

#include "io/schedule_lines.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {
namespace {

TEST(PlanIo, RoundTripIsExact) {
  Plan plan;
  plan.stats.set("algorithm", std::string("c-repair"));
  plan.stats.set("solved", true);
  plan.stats.set("waits", 12LL);
  plan.stats.set("runtime", 0.1 + 0.2);
  AgentPlan a;
  a.name = "agent0";
  a.trajectory.points = {
      {0.0, Vec2(1, 2)}, {1.0 / 3.0, Vec2(1.0 + 1.0 / 3.0, 2)}, {7.25, Vec2(5, 2)}};
  a.stats.set("waits", 3LL);
  plan.schedule.push_back(a);
  testing::TempDir dir;
  writePlanFile(dir / "p.yaml", plan);
  const Plan back = readPlanFile(dir / "p.yaml");
  ASSERT_EQ(back.schedule.size(), 1u);
  EXPECT_EQ(back.schedule[0].name, "agent0");
  ASSERT_EQ(back.schedule[0].trajectory.points.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.schedule[0].trajectory.points[i].t, a.trajectory.points[i].t);
    EXPECT_EQ(back.schedule[0].trajectory.points[i].p, a.trajectory.points[i].p);
  }
  EXPECT_EQ(std::get<std::string>(*back.stats.find("algorithm")), "c-repair");
  EXPECT_EQ(std::get<bool>(*back.stats.find("solved")), true);
  EXPECT_EQ(std::get<long long>(*back.stats.find("waits")), 12);
  EXPECT_EQ(back.stats.number("runtime"), 0.1 + 0.2);
  EXPECT_EQ(back.schedule[0].stats.number("waits"), 3.0);
}

TEST(PlanIo, FlowtimeCountsTheLastArrival) {
  Plan plan;
  AgentPlan a;
  a.name = "a";
  // Leaves the goal and comes back: arrival is the second visit, trailing waits excluded.
  a.trajectory.points = {
      {0, Vec2(0, 0)}, {1, Vec2(1, 0)}, {2, Vec2(0, 0)}, {3, Vec2(1, 0)}, {9, Vec2(1, 0)}};
  plan.schedule.push_back(a);
  EXPECT_DOUBLE_EQ(flowtimeOf(plan), 3.0);
  EXPECT_DOUBLE_EQ(makespanOf(plan), 3.0);
}

TEST(PlanIo, NoHalfWrittenFileOnFailure) {
  testing::TempDir dir;
  Plan plan;
  EXPECT_THROW(writePlanFile(dir / "missing-dir" / "p.yaml", plan), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing-dir"));
}

// What parsePlanYaml makes of a text, or its message: equal to what yaml-cpp alone makes of it.
std::string readingOf(const std::string& text, bool treeOnly) {
  try {
    const Plan p = treeOnly ? parsePlanYamlTree(text, "p.yaml") : parsePlanYaml(text, "p.yaml");
    std::ostringstream out;
    out.precision(17);
    out << "source " << p.source.scenario << " " << p.source.agents << "\n";
    writePlanYaml(out, p);  // shortest exact numbers, so equal text is equal plans
    return out.str();
  } catch (const InputError& e) {
    return std::string("refused: ") + e.what();
  }
}

// Plans in the writer's form (read line by line) come back exactly, as yaml-cpp reads them.
TEST(PlanIo, WrittenScheduleReadsAsTheTreeReadsIt) {
  Rng rng(5);
  const std::vector<std::string> names = {"agent", "a b", "- x", "null", "\"q\"", "k:", "#", "é"};
  const std::vector<double> special = {0.0, -0.0, 1e-300, DBL_MIN, 1e300, -2.5, 1.0 / 3.0, 1e21};
  for (int round = 0; round < 40; ++round) {
    Plan plan;
    plan.source = {round % 2 ? "dir/s.scen" : "a b.yaml", static_cast<int>(rng.below(9))};
    plan.stats.set("algorithm", std::string("c-repair"));
    const int n = 1 + static_cast<int>(rng.below(4));
    for (int i = 0; i < n; ++i) {
      AgentPlan a;
      a.name = names[rng.below(names.size())] + std::to_string(i);
      for (int k = 0; k < 1 + static_cast<int>(rng.below(5)); ++k) {
        const double v =
            rng.below(3) == 0 ? special[rng.below(special.size())] : rng.uniform(-1e6, 1e6);
        a.trajectory.points.push_back({rng.uniform(0, 1e9), Vec2(v, rng.uniform(0, 100))});
      }
      if (rng.below(2)) a.stats.set("waits", static_cast<long long>(rng.below(50)));
      plan.schedule.push_back(a);
    }
    std::ostringstream text;
    writePlanYaml(text, plan);
    ASSERT_TRUE(splitScheduleLines(text.str())) << "not read line by line:\n" << text.str();
    const std::string fast = readingOf(text.str(), false);
    EXPECT_EQ(fast, readingOf(text.str(), true));
    const Plan back = parsePlanYaml(text.str(), "p.yaml");
    EXPECT_EQ(back.source.scenario, plan.source.scenario);
    EXPECT_EQ(back.source.agents, plan.source.agents);
    ASSERT_EQ(back.schedule.size(), plan.schedule.size());
    for (std::size_t i = 0; i < plan.schedule.size(); ++i) {
      EXPECT_EQ(back.schedule[i].name, plan.schedule[i].name);
      ASSERT_EQ(back.schedule[i].trajectory.points.size(),
                plan.schedule[i].trajectory.points.size());
      for (std::size_t k = 0; k < plan.schedule[i].trajectory.points.size(); ++k) {
        EXPECT_EQ(back.schedule[i].trajectory.points[k].t, plan.schedule[i].trajectory.points[k].t);
        EXPECT_EQ(back.schedule[i].trajectory.points[k].p, plan.schedule[i].trajectory.points[k].p);
      }
    }
  }
}

// Texts near the writer's form, good and bad: the line reader gives way to yaml-cpp, so the plan
// or the one-line message is the same as before it existed.
TEST(PlanIo, OtherSpellingsReadAsTheTreeReadsThem) {
  const std::string head = "statistics: {algorithm: x}\nschedule:\n  a:\n";
  const std::string wp = "    - {x: 1, y: 2, t: 0}\n";
  const std::vector<std::string> texts = {
      head + wp + "    - {x: 1, y: 2, t: .inf}\n",                // not finite
      head + wp + "    - {x: 1, y: 2, t: 1e999}\n",               // overflows
      head + wp + "    - {x: 1, y: 2, t: 5e-324}\n",              // subnormal
      head + wp + "    - {x: 0x10, y: 2, t: 1}\n",                // not the writer's number
      head + wp + "    # a comment\n    - {x: 1, y: 2, t: 1}\n",  // a comment line
      head + wp + "\n    - {x: 1, y: 2, t: 1}\n",                 // a blank line
      head + "    - {x: 1, y: 2, t: 0}\r\n",                      // CRLF
      head + "    - {y: 2, x: 1, t: 0}\n",                        // another key order
      head + "    - {x: 1, y: 2}\n",                              // no t
      head + wp + "  a:\n" + wp,                                  // a name twice
      head + wp + "  b:\n",                                       // no waypoints
      head + wp + "schedule:\n  c:\n" + wp,                       // a second schedule
      "statistics:\n  note: \"x\nschedule:\n  a:\n" + wp + "  \"\nschedule: {}\n",  // in a string
      "schedule:\n  a:\n" + wp + "agents: {a: {waits: 2}}\nsource: {scenario: s, agents: -1}\n",
      "source: [1]\nschedule:\n  a:\n" + wp,
      "schedule:\n  a:\n" + wp + "  b: [{x: 3, y: 4, t: 0}]\n" + "  \"c d\":\n" + wp,
      "schedule:\n  a:\n" + wp + "---\nschedule: {}\n",  // a second document
      "schedule:\n  a:\n" + wp + "  \x01:\n" + wp,       // a control character
  };
  for (const std::string& text : texts) {
    EXPECT_EQ(readingOf(text, false), readingOf(text, true)) << text;
  }
}

}  // namespace
}  // namespace wfsim
